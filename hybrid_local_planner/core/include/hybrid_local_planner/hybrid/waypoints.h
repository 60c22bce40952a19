#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// One waypoint: a point of the plan, in the costmap frame.
struct Waypoint {
  /// x position (m).
  double x = 0.0;
  /// y position (m).
  double y = 0.0;
  /// Direction of the plan at this point (rad).
  double yaw = 0.0;
  /// Arc length along the plan from the plan pose closest to the robot (m).
  double arc_length = 0.0;
};

/// How the waypoints ended, when fewer than the requested number are distinct plan points.
enum class WaypointEnd {
  /// All waypoints lie on the plan before its end and inside the costmap.
  kFull,
  /// The plan ended first: the remaining waypoints are the goal (the last plan pose) repeated.
  kGoal,
  /// The plan left the costmap first: the last waypoint is where it leaves, and there are fewer waypoints.
  kCostmapEdge,
};

/// The waypoints of one cycle.
struct WaypointSet {
  /// Waypoints in order along the plan; empty when none could be placed (see message).
  std::vector<Waypoint> points;
  /// Index of the plan pose closest to the robot (where the walk starts); meaningless when points is empty.
  std::size_t closest_index = 0;
  /// Arc length between waypoints that was used (m).
  double spacing = 0.0;
  /// How the sequence ended.
  WaypointEnd end = WaypointEnd::kFull;
  /// Plan length from the closest pose to the plan's end (m): the progress measure of the watchdog.
  double remaining_plan_length = 0.0;
  /// Why there are no waypoints; "" otherwise.
  std::string message;
};

/**
 * Spacing that makes `num_waypoints` waypoints span the plan inside the local window: the window radius
 * (half the larger costmap side, the radius DWA crops the plan to) divided by the number of waypoints.
 * For a 6 x 6 m costmap and 8 waypoints: 3 m / 8 = 0.375 m.
 */
double defaultWaypointSpacing(const CostmapView& costmap, int num_waypoints);

/**
 * Waypoints from the plan (costmap frame): starting at the plan pose closest to the robot, the points at arc lengths spacing, 2·spacing, ... num_waypoints·spacing along the plan. When the plan
 * ends first, the remaining waypoints are the last plan pose. Only the stretch of the plan from the closest pose
 * up to where it first leaves the costmap counts: when it leaves before the last waypoint, the point where it
 * leaves is the last waypoint (when farther than 1e-6 m from the previous one) and there are fewer waypoints.
 * `spacing` <= 0 uses defaultWaypointSpacing. Empty with a message when the plan is empty or its closest pose is
 * off the costmap. A plan made of one pose gives num_waypoints copies of it.
 *
 * The closest pose is searched from `search_from` on, among the poses at most `search_length` metres of arc
 * beyond it (the first of equal ones): a plan that comes back near itself (a U-turn round a wall) must not make
 * the walk jump to its return leg. HybridPlanner passes the previous cycle's closest pose and the local window
 * radius.
 */
WaypointSet generateWaypoints(const Plan& plan, const Pose2D& robot, const CostmapView& costmap, int num_waypoints,
                              double spacing, std::size_t search_from = 0,
                              double search_length = std::numeric_limits<double>::infinity());

/// "full", "goal" or "costmap_edge".
const char* waypointEndName(WaypointEnd end);

}  // namespace hybrid
}  // namespace hybrid_local_planner
