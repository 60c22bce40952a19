#include <gtest/gtest.h>

#include "hybrid_test_support.h"
#include "hybrid_local_planner/hybrid/clearance.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

using test_support::Grid;
using test_support::waypointsAt;

// 2 x 2 m at 10 cm, origin (0, 0). The robot sits in cell (2, 10); waypoints along row 10 at cells 5, 8, 11, 14.
const Pose2D kRobot{0.25, 1.05, 0.0};
WaypointSet rowWaypoints() { return waypointsAt({{0.55, 1.05}, {0.85, 1.05}, {1.15, 1.05}, {1.45, 1.05}}); }
const BlockingRule kDefaultRule{253, false};

TEST(Clearance, FreeGridIsClear) {
  const Grid grid(20, 20, 0.1);
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, rowWaypoints(), kDefaultRule);
  EXPECT_TRUE(v.checked);
  EXPECT_FALSE(v.blocked);
  ASSERT_EQ(v.path.size(), 5u);
  EXPECT_DOUBLE_EQ(v.path[0].x, 0.25);
  EXPECT_NEAR(v.path_length, 1.2, 1e-12);
  // Cells 2..5, 5..8, 8..11, 11..14: four lines of four cells.
  EXPECT_EQ(v.cells_traced, 16u);
}

TEST(Clearance, ObstacleBetweenTwoWaypoints) {
  Grid grid(20, 20, 0.1);
  grid.set(6, 10, 254);
  grid.set(7, 10, 254);
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, rowWaypoints(), kDefaultRule);
  ASSERT_TRUE(v.blocked);
  // Cell 6's centre (0.65, 1.05), 0.4 m from the robot along the path, on the segment w1 -> w2.
  EXPECT_NEAR(v.first_blocked.x, 0.65, 1e-12);
  EXPECT_NEAR(v.first_blocked.y, 1.05, 1e-12);
  EXPECT_NEAR(v.blocked_distance, 0.4, 1e-12);
  EXPECT_EQ(v.blocked_segment, 1u);
  EXPECT_EQ(v.blocked_cost, 254);
  // The stretch ends with cell 7 (0.5 m along).
  EXPECT_NEAR(v.blocked_stretch_end, 0.5, 1e-12);
  // Neither waypoint's own cell is blocked: boxes around waypoints would have missed it.
  EXPECT_FALSE(pointBlocked(grid.view, kDefaultRule, 0.55, 1.05));
  EXPECT_FALSE(pointBlocked(grid.view, kDefaultRule, 0.85, 1.05));
}

TEST(Clearance, ObstacleOnAWaypoint) {
  Grid grid(20, 20, 0.1);
  grid.set(8, 10, 253);  // inscribed: exactly the threshold
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, rowWaypoints(), kDefaultRule);
  ASSERT_TRUE(v.blocked);
  EXPECT_NEAR(v.blocked_distance, 0.6, 1e-12);
  EXPECT_EQ(v.blocked_segment, 1u);  // reached first as the end of w1 -> w2
  EXPECT_EQ(v.blocked_cost, 253);
  EXPECT_NEAR(v.blocked_stretch_end, 0.6, 1e-12);
}

TEST(Clearance, WallThePathSkirts) {
  Grid grid(20, 20, 0.1);
  for (unsigned int x = 0; x < 20; ++x) {
    grid.set(x, 11, 254);  // the wall, one row above the path
    grid.set(x, 10, 252);  // its inflation under the path: costly but not inscribed
  }
  EXPECT_FALSE(checkClearance(grid.view, kRobot, rowWaypoints(), kDefaultRule).blocked);
  // With the threshold lowered to 252 the same path is blocked from the robot's own cell on.
  const ClearanceVerdict strict = checkClearance(grid.view, kRobot, rowWaypoints(), BlockingRule{252, false});
  ASSERT_TRUE(strict.blocked);
  EXPECT_NEAR(strict.blocked_distance, 0.0, 1e-12);
  EXPECT_EQ(strict.blocked_segment, 0u);
  EXPECT_NEAR(strict.blocked_stretch_end, 1.2, 1e-12);
}

TEST(Clearance, UnknownCellsBlockOnlyWhenConfigured) {
  Grid grid(20, 20, 0.1);
  grid.set(10, 10, 255);
  EXPECT_FALSE(checkClearance(grid.view, kRobot, rowWaypoints(), BlockingRule{253, false}).blocked);
  const ClearanceVerdict v = checkClearance(grid.view, kRobot, rowWaypoints(), BlockingRule{253, true});
  ASSERT_TRUE(v.blocked);
  EXPECT_EQ(v.blocked_cost, 255);
  EXPECT_NEAR(v.blocked_distance, 0.8, 1e-12);
  EXPECT_EQ(v.blocked_segment, 2u);

  // A costmap of unknown cells: clear by default, blocked at the robot when unknown blocks.
  const Grid unknown(20, 20, 0.1, 0.0, 0.0, 255);
  EXPECT_FALSE(checkClearance(unknown.view, kRobot, rowWaypoints(), BlockingRule{253, false}).blocked);
  EXPECT_TRUE(checkClearance(unknown.view, kRobot, rowWaypoints(), BlockingRule{253, true}).blocked);
}

TEST(Clearance, DiagonalSegmentTracesTheBresenhamCells) {
  Grid grid(20, 20, 0.1);
  const Pose2D robot{0.25, 0.25, 0.0};
  const WaypointSet w = waypointsAt({{1.25, 1.25}});
  grid.set(3, 2, 254);  // beside the diagonal
  EXPECT_FALSE(checkClearance(grid.view, robot, w, kDefaultRule).blocked);
  grid.set(7, 7, 254);  // on it
  const ClearanceVerdict v = checkClearance(grid.view, robot, w, kDefaultRule);
  ASSERT_TRUE(v.blocked);
  EXPECT_NEAR(v.blocked_distance, std::hypot(0.5, 0.5), 1e-12);
  EXPECT_EQ(v.cells_traced, 7u);  // (2,2) .. (8,8): the trace stops at the first free cell after the stretch
}

TEST(Clearance, NotCheckedWithoutWaypointsOrOffTheMap) {
  const Grid grid(20, 20, 0.1);
  EXPECT_FALSE(checkClearance(grid.view, kRobot, WaypointSet{}, kDefaultRule).checked);
  EXPECT_FALSE(checkClearance(grid.view, {5.0, 5.0, 0.0}, rowWaypoints(), kDefaultRule).checked);
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
