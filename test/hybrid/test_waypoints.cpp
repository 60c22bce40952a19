#include <gtest/gtest.h>

#include <cmath>

#include "hybrid_test_support.h"
#include "hybrid_local_planner/hybrid/waypoints.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

using test_support::Grid;
using test_support::straightPlan;

// A 6 x 6 m rolling window at 5 cm, centred on the origin: x and y in [-3, 3).
Grid window6m() { return Grid(120, 120, 0.05, -3.0, -3.0); }

TEST(DefaultWaypointSpacing, EightWaypointsSpanTheLocalWindowRadius) {
  const Grid grid = window6m();
  // Radius 3 m (half the larger side) / 8 waypoints.
  EXPECT_DOUBLE_EQ(defaultWaypointSpacing(grid.view, 8), 0.375);
  // A 4 x 6 m costmap: the larger side counts.
  const Grid wide(80, 120, 0.05);
  EXPECT_DOUBLE_EQ(defaultWaypointSpacing(wide.view, 8), 0.375);
  EXPECT_DOUBLE_EQ(defaultWaypointSpacing(grid.view, 4), 0.75);
}

TEST(GenerateWaypoints, StraightPlanEndingInsideTheWindowRepeatsTheGoal) {
  const Grid grid = window6m();
  // Plan from x = -1 to 2.5 along y = 0; robot at the origin, closest pose x = 0 (index 10).
  const Plan plan = straightPlan(-1.0, 2.5, 0.0, 0.1);
  const WaypointSet w = generateWaypoints(plan, {0.02, 0.01, 0.0}, grid.view, 8, 0.0);
  ASSERT_EQ(w.points.size(), 8u);
  EXPECT_EQ(w.closest_index, 10u);
  EXPECT_DOUBLE_EQ(w.spacing, 0.375);
  EXPECT_EQ(w.end, WaypointEnd::kGoal);
  // 0.375, 0.75, ..., 2.25 on the plan; 2.625 is past its end (2.5), so the last two are the goal.
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(w.points[k].x, 0.375 * (k + 1), 1e-9) << k;
    EXPECT_NEAR(w.points[k].y, 0.0, 1e-12);
    EXPECT_NEAR(w.points[k].arc_length, 0.375 * (k + 1), 1e-9);
  }
  EXPECT_NEAR(w.points[6].x, 2.5, 1e-9);
  EXPECT_NEAR(w.points[7].x, 2.5, 1e-9);
  EXPECT_NEAR(w.remaining_plan_length, 2.5, 1e-9);
}

TEST(GenerateWaypoints, StraightPlanLeavingTheWindowEndsAtTheEdge) {
  const Grid grid = window6m();
  const Plan plan = straightPlan(-1.0, 10.0, 0.0, 0.1);
  const WaypointSet w = generateWaypoints(plan, {0.0, 0.0, 0.0}, grid.view, 8, 0.5);
  // 0.5 .. 2.5 lie inside; 3.0 is the far edge (x < 3 only), so the sixth and last is the exit point.
  ASSERT_EQ(w.points.size(), 6u);
  EXPECT_EQ(w.end, WaypointEnd::kCostmapEdge);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(w.points[k].x, 0.5 * (k + 1), 1e-9);
  }
  EXPECT_NEAR(w.points[5].x, 3.0, 1e-6);
  EXPECT_LT(w.points[5].x, 3.0);
  // With the default spacing the eighth waypoint (3.0 m) falls on the edge and becomes the exit point.
  const WaypointSet d = generateWaypoints(plan, {0.0, 0.0, 0.0}, grid.view, 8, 0.0);
  ASSERT_EQ(d.points.size(), 8u);
  EXPECT_NEAR(d.points[6].x, 2.625, 1e-9);
  EXPECT_NEAR(d.points[7].x, 3.0, 1e-6);
  EXPECT_EQ(d.end, WaypointEnd::kCostmapEdge);
}

TEST(GenerateWaypoints, CurvedPlanFollowsTheCornerByArcLength) {
  const Grid grid = window6m();
  // An L: (0, 0) -> (1, 0) -> (1, 2), poses every 0.1 m.
  Plan plan = straightPlan(0.0, 1.0, 0.0, 0.1);
  for (int i = 1; i <= 20; ++i) {
    plan.push_back({1.0, 0.1 * i, M_PI / 2});
  }
  // Robot beside x = 0.3: the walk starts there (index 3).
  const WaypointSet w = generateWaypoints(plan, {0.33, 0.2, 0.0}, grid.view, 8, 0.375);
  EXPECT_EQ(w.closest_index, 3u);
  ASSERT_EQ(w.points.size(), 8u);
  // Arc 0.375 -> x 0.675; 0.75 -> the corner plus 0.05 up; then every 0.375 up the second leg.
  EXPECT_NEAR(w.points[0].x, 0.675, 1e-9);
  EXPECT_NEAR(w.points[0].y, 0.0, 1e-9);
  EXPECT_NEAR(w.points[0].yaw, 0.0, 1e-9);
  EXPECT_NEAR(w.points[1].x, 1.0, 1e-9);
  EXPECT_NEAR(w.points[1].y, 0.05, 1e-9);
  EXPECT_NEAR(w.points[1].yaw, M_PI / 2, 1e-9);
  EXPECT_NEAR(w.points[2].y, 0.425, 1e-9);
  EXPECT_NEAR(w.points[3].y, 0.8, 1e-9);
  EXPECT_NEAR(w.points[4].y, 1.175, 1e-9);
  EXPECT_NEAR(w.points[5].y, 1.55, 1e-9);
  EXPECT_NEAR(w.points[6].y, 1.925, 1e-9);
  // Arc 3.0 would be 2.3 up the second leg, which ends at 2.0: the goal.
  EXPECT_NEAR(w.points[7].x, 1.0, 1e-9);
  EXPECT_NEAR(w.points[7].y, 2.0, 1e-9);
  EXPECT_EQ(w.end, WaypointEnd::kGoal);
  EXPECT_NEAR(w.remaining_plan_length, 0.7 + 2.0, 1e-9);
  // Every waypoint but the goal copy is spacing apart along the plan.
  for (int k = 1; k < 7; ++k) {
    EXPECT_NEAR(w.points[k].arc_length - w.points[k - 1].arc_length, 0.375, 1e-9);
  }
}

// A U: out along y = 0 to x = 2, across to y = 0.6, back along y = 0.6. Poses every 0.1 m.
Plan uTurn() {
  Plan plan = straightPlan(0.0, 2.0, 0.0, 0.1);
  for (int i = 1; i <= 6; ++i) {
    plan.push_back({2.0, 0.1 * i, M_PI / 2});
  }
  for (int i = 1; i <= 20; ++i) {
    plan.push_back({2.0 - 0.1 * i, 0.6, M_PI});
  }
  return plan;
}

TEST(GenerateWaypoints, ClosestPoseSearchDoesNotJumpToTheReturnLeg) {
  const Grid grid = window6m();
  const Plan plan = uTurn();
  // The robot has drifted towards the return leg: (0.3, 0.6) is 0.25 m away, (0.3, 0) 0.35 m.
  const Pose2D robot{0.3, 0.35, 0.0};
  const WaypointSet anywhere = generateWaypoints(plan, robot, grid.view, 4, 0.5);
  EXPECT_EQ(anywhere.closest_index, 43u);  // (0.3, 0.6) on the way back
  // Searching forward from the last closest pose (index 2, x = 0.2) over 3 m of arc stays on the way out.
  const WaypointSet forward = generateWaypoints(plan, robot, grid.view, 4, 0.5, 2, 3.0);
  EXPECT_EQ(forward.closest_index, 3u);
  ASSERT_EQ(forward.points.size(), 4u);
  EXPECT_NEAR(forward.points[0].x, 0.8, 1e-9);
  EXPECT_NEAR(forward.points[3].x, 2.0, 1e-9);  // arc 2.0: the corner
  EXPECT_NEAR(forward.points[3].y, 0.3, 1e-9);
  // The arc to the return leg's (0.3, 0.6) from index 2 is 1.8 + 0.6 + 1.7 = 4.1 m: found with 4.2 m.
  EXPECT_EQ(generateWaypoints(plan, robot, grid.view, 4, 0.5, 2, 4.2).closest_index, 43u);
}

TEST(GenerateWaypoints, ShortPlans) {
  const Grid grid = window6m();
  const WaypointSet two = generateWaypoints({{0.0, 0.0, 0.0}, {0.5, 0.0, 0.3}}, {0.0, 0.0, 0.0}, grid.view, 8, 0.0);
  ASSERT_EQ(two.points.size(), 8u);
  EXPECT_NEAR(two.points[0].x, 0.375, 1e-12);
  for (int k = 1; k < 8; ++k) {
    EXPECT_NEAR(two.points[k].x, 0.5, 1e-12);
    EXPECT_NEAR(two.points[k].yaw, 0.3, 1e-12);  // the goal copies carry the goal's heading
  }
  EXPECT_EQ(two.end, WaypointEnd::kGoal);

  const WaypointSet one = generateWaypoints({{1.0, -1.0, 0.7}}, {0.0, 0.0, 0.0}, grid.view, 8, 0.0);
  ASSERT_EQ(one.points.size(), 8u);
  for (const Waypoint& p : one.points) {
    EXPECT_DOUBLE_EQ(p.x, 1.0);
    EXPECT_DOUBLE_EQ(p.y, -1.0);
  }
  EXPECT_DOUBLE_EQ(one.remaining_plan_length, 0.0);
}

TEST(GenerateWaypoints, PlanPartlyOffTheCostmap) {
  const Grid grid = window6m();
  // Starts far behind, off the map; only the stretch from the closest pose forward counts.
  const WaypointSet behind = generateWaypoints(straightPlan(-8.0, 1.5, 0.0, 0.1), {0.0, 0.0, 0.0}, grid.view, 4, 0.25);
  ASSERT_EQ(behind.points.size(), 4u);
  EXPECT_NEAR(behind.points[0].x, 0.25, 1e-9);
  EXPECT_NEAR(behind.points[3].x, 1.0, 1e-9);
  EXPECT_EQ(behind.end, WaypointEnd::kFull);

  // Leaves through the top edge (y < 3) going up from (0, 2): waypoints at 2.5, then the exit point.
  Plan up;
  for (int i = 0; i <= 40; ++i) {
    up.push_back({0.0, 2.0 + 0.1 * i, M_PI / 2});
  }
  const WaypointSet top = generateWaypoints(up, {0.0, 2.0, 0.0}, grid.view, 8, 0.5);
  ASSERT_EQ(top.points.size(), 2u);
  EXPECT_NEAR(top.points[0].y, 2.5, 1e-9);
  EXPECT_NEAR(top.points[1].y, 3.0, 1e-6);
  EXPECT_EQ(top.end, WaypointEnd::kCostmapEdge);

  // The whole plan lies off the map: no waypoints, and the message says why.
  const WaypointSet off = generateWaypoints(straightPlan(-2.0, 2.0, 4.0, 0.1), {0.0, 0.0, 0.0}, grid.view, 8, 0.0);
  EXPECT_TRUE(off.points.empty());
  EXPECT_NE(off.message.find("off the local costmap"), std::string::npos) << off.message;

  const WaypointSet empty = generateWaypoints({}, {0.0, 0.0, 0.0}, grid.view, 8, 0.0);
  EXPECT_TRUE(empty.points.empty());
  EXPECT_EQ(empty.message, "the global plan is empty");
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
