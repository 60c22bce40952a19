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


// Rule visible. The robot at cell (2, 10), the waypoints along row 10 (cells 4, 6, ..., 18) unless said otherwise.

TEST(SacGoalVisible, ClearPathInSightGivesTheFarthestWaypoint) {
  const Grid grid(20, 20, 0.1);
  const SacGoal g = goalFor(grid, SacGoalRule::kVisible);
  ASSERT_TRUE(g.valid);
  EXPECT_EQ(g.waypoint_index, 7u);
  EXPECT_NEAR(g.x, 1.85, 1e-12);
  EXPECT_FALSE(g.all_blocked);
  // At most 0.9 m from the robot: w4 (0.8 m away), not w5 (1.0 m).
  const WaypointSet w = eightWaypoints();
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, w, kRule);
  EXPECT_EQ(chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kVisible, 1.0, 0.9).waypoint_index, 3u);
  EXPECT_EQ(chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kVisible, 1.0, 0.0).waypoint_index, 7u);
}

TEST(SacGoalVisible, WallCornerHidesTheWaypointsRoundIt) {
  // The plan runs along row 2 to column 10, then up column 10; a wall at columns 8-9 from row 5 up stands inside
  // the bend. The traced path is clear, but the robot at cell (2, 2) does not see past the wall's end.
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 8; x <= 9; ++x) {
    for (unsigned int y = 5; y < 20; ++y) {
      grid.set(x, y, 254);
    }
  }
  const Pose2D robot{0.25, 0.25, 0.0};
  const WaypointSet w = waypointsAt({{0.45, 0.25}, {0.65, 0.25}, {0.85, 0.25}, {1.05, 0.25}, {1.05, 0.45},
                                     {1.05, 0.65}, {1.05, 0.85}, {1.05, 1.05}});
  const ClearanceVerdict v = checkClearance(grid.view, robot, w, kRule);
  ASSERT_FALSE(v.blocked);
  // (1.05, 0.45) is seen (the line passes below the wall's end at row 5); (1.05, 0.65) is not.
  const SacGoal g = chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kVisible);
  EXPECT_EQ(g.waypoint_index, 4u);
  EXPECT_NEAR(g.y, 0.45, 1e-12);
  // The other rules take the first waypoint on a clear path.
  EXPECT_EQ(chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kFirstFreeAfterBlocked).waypoint_index, 0u);
}

TEST(SacGoalVisible, ShadowBehindAnObstacle) {
  // Cells 7-11 of row 10 block (w3 and w4); w5..w8 lie in the obstacle's shadow. The first blocked cell is 0.5 m
  // along the path from the robot.
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 7; x <= 11; ++x) {
    grid.set(x, 10, 254);
  }
  const WaypointSet w = eightWaypoints();
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, w, kRule);
  ASSERT_TRUE(v.blocked);
  EXPECT_FALSE(waypointVisible(grid.view, kRule, kRobot.x, kRobot.y, 1.25, 1.05));
  EXPECT_TRUE(waypointVisible(grid.view, kRule, kRobot.x, kRobot.y, 0.65, 1.05));
  // Closer to the blocked cell than the approach distance: beyond the stretch (w5), as first_free_after_blocked.
  const SacGoal near = chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kVisible, 1.0);
  EXPECT_EQ(near.waypoint_index, 4u);
  // Still farther than the approach distance: the farthest waypoint seen before the obstacle (w2).
  const SacGoal far = chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kVisible, 0.3);
  EXPECT_EQ(far.waypoint_index, 1u);
  EXPECT_NEAR(far.x, 0.65, 1e-12);
}

TEST(SacGoalVisible, WaypointSeenBeyondTheObstacleIsPreferred) {
  // The plan runs through cells 7-11 of row 10, then steps up to row 14: the robot sees w5..w8 past the obstacle.
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 7; x <= 11; ++x) {
    grid.set(x, 10, 254);
  }
  const WaypointSet w = waypointsAt({{0.45, 1.05}, {0.65, 1.05}, {0.85, 1.05}, {1.05, 1.05}, {1.25, 1.45},
                                     {1.45, 1.45}, {1.65, 1.45}, {1.85, 1.45}});
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, w, kRule);
  ASSERT_TRUE(v.blocked);
  for (double approach : {0.0, 1.0, 5.0}) {
    const SacGoal g = chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kVisible, approach);
    EXPECT_EQ(g.waypoint_index, 7u) << approach;
    EXPECT_FALSE(g.all_blocked);
  }
  // first_free_after_blocked takes the first free one beyond the stretch instead.
  EXPECT_EQ(chooseSacGoal(w, v, grid.view, kRule, SacGoalRule::kFirstFreeAfterBlocked).waypoint_index, 4u);
}

TEST(SacGoalVisible, UnknownCellIsNotSeen) {
  Grid grid(20, 20, 0.1);
  grid.set(18, 10, 255);  // w8 unknown; unknown does not block (the line to w7 is clear)
  EXPECT_EQ(goalFor(grid, SacGoalRule::kVisible).waypoint_index, 6u);
  EXPECT_FALSE(waypointVisible(grid.view, kRule, kRobot.x, kRobot.y, 1.85, 1.05));
}

TEST(SacGoalVisible, RobotInsideAnInscribedZoneStillSeesOut) {
  Grid grid(20, 20, 0.1);
  grid.set(2, 10, 253);
  grid.set(3, 10, 253);
  EXPECT_TRUE(waypointVisible(grid.view, kRule, kRobot.x, kRobot.y, 1.85, 1.05));
  grid.set(12, 10, 254);
  EXPECT_FALSE(waypointVisible(grid.view, kRule, kRobot.x, kRobot.y, 1.85, 1.05));
  EXPECT_FALSE(waypointVisible(grid.view, kRule, kRobot.x, kRobot.y, 5.0, 1.05));  // off the costmap
}

TEST(SacGoalVisible, EverythingBlockedGivesTheLastWaypoint) {
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 4; x <= 18; x += 2) {
    grid.set(x, 10, 254);
  }
  const SacGoal g = goalFor(grid, SacGoalRule::kVisible);
  EXPECT_TRUE(g.all_blocked);
  EXPECT_EQ(g.waypoint_index, 7u);
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
