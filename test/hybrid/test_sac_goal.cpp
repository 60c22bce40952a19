#include <gtest/gtest.h>

#include "hybrid_test_support.h"
#include "hybrid_local_planner/hybrid/sac_goal.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

using test_support::Grid;
using test_support::waypointsAt;

// 2 x 2 m at 10 cm; robot in cell (2, 10); eight waypoints along row 10 at cells 4, 6, ..., 18.
const Pose2D kRobot{0.25, 1.05, 0.0};
const BlockingRule kRule{253, false};

WaypointSet eightWaypoints() {
  std::vector<std::pair<double, double>> points;
  for (int k = 0; k < 8; ++k) {
    points.push_back({0.45 + 0.2 * k, 1.05});
  }
  return waypointsAt(points);
}

SacGoal goalFor(const Grid& grid, SacGoalRule rule) {
  const WaypointSet w = eightWaypoints();
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, w, kRule);
  return chooseSacGoal(w, v, grid.view, kRule, rule);
}

TEST(SacGoal, ClearPathGivesTheFirstWaypointUnderBothRules) {
  const Grid grid(20, 20, 0.1);
  for (SacGoalRule rule : {SacGoalRule::kFirstFree, SacGoalRule::kFirstFreeAfterBlocked}) {
    const SacGoal g = goalFor(grid, rule);
    ASSERT_TRUE(g.valid);
    EXPECT_EQ(g.waypoint_index, 0u);
    EXPECT_DOUBLE_EQ(g.x, 0.45);
    EXPECT_FALSE(g.all_blocked);
  }
}

TEST(SacGoal, ObstacleAcrossWaypointsThreeAndFour) {
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 7; x <= 11; ++x) {
    grid.set(x, 10, 254);  // covers w3 (cell 8) and w4 (cell 10)
  }
  // The seed's rule: w1 is free.
  const SacGoal first = goalFor(grid, SacGoalRule::kFirstFree);
  EXPECT_EQ(first.waypoint_index, 0u);
  // After the stretch: it ends with cell 11 (0.9 m along); w5 (cell 12) is 1.0 m along and free.
  const SacGoal after = goalFor(grid, SacGoalRule::kFirstFreeAfterBlocked);
  ASSERT_TRUE(after.valid);
  EXPECT_EQ(after.waypoint_index, 4u);
  EXPECT_NEAR(after.x, 1.25, 1e-12);
  EXPECT_FALSE(after.all_blocked);
}

TEST(SacGoal, FirstWaypointOnTheObstacle) {
  Grid grid(20, 20, 0.1);
  grid.set(4, 10, 254);
  EXPECT_EQ(goalFor(grid, SacGoalRule::kFirstFree).waypoint_index, 1u);
  EXPECT_EQ(goalFor(grid, SacGoalRule::kFirstFreeAfterBlocked).waypoint_index, 1u);
}

TEST(SacGoal, EveryWaypointBlockedGivesTheLastOne) {
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 4; x <= 18; x += 2) {
    grid.set(x, 10, 254);
  }
  for (SacGoalRule rule : {SacGoalRule::kFirstFree, SacGoalRule::kFirstFreeAfterBlocked}) {
    const SacGoal g = goalFor(grid, rule);
    ASSERT_TRUE(g.valid);
    EXPECT_TRUE(g.all_blocked);
    EXPECT_EQ(g.waypoint_index, 7u);
    EXPECT_NEAR(g.x, 1.85, 1e-12);
  }
}

TEST(SacGoal, NothingFreeBeyondTheStretch) {
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 7; x < 20; ++x) {
    grid.set(x, 10, 254);
  }
  const SacGoal after = goalFor(grid, SacGoalRule::kFirstFreeAfterBlocked);
  EXPECT_TRUE(after.all_blocked);
  EXPECT_EQ(after.waypoint_index, 7u);
  // The seed's rule still finds w1.
  EXPECT_EQ(goalFor(grid, SacGoalRule::kFirstFree).waypoint_index, 0u);
}

TEST(SacGoal, UnknownWaypointFollowsTheParameter) {
  Grid grid(20, 20, 0.1);
  grid.set(4, 10, 255);
  const WaypointSet w = eightWaypoints();
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, w, kRule);
  EXPECT_EQ(chooseSacGoal(w, v, grid.view, BlockingRule{253, false}, SacGoalRule::kFirstFree).waypoint_index, 0u);
  EXPECT_EQ(chooseSacGoal(w, v, grid.view, BlockingRule{253, true}, SacGoalRule::kFirstFree).waypoint_index, 1u);
}

TEST(SacGoal, NoWaypointsNoGoal) {
  const Grid grid(20, 20, 0.1);
  EXPECT_FALSE(chooseSacGoal(WaypointSet{}, ClearanceVerdict{}, grid.view, kRule, SacGoalRule::kFirstFree).valid);
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
