#pragma once

#include <cstddef>
#include <string>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/hybrid/clearance.h"
#include "hybrid_local_planner/hybrid/parameters.h"
#include "hybrid_local_planner/hybrid/waypoints.h"

namespace hybrid_local_planner {
namespace hybrid {

/// The goal handed to SAC.
struct SacGoal {
  /// A goal was chosen (false only without waypoints).
  bool valid = false;
  /// Index of the chosen waypoint.
  std::size_t waypoint_index = 0;
  /// Goal position (m), costmap frame.
  double x = 0.0;
  /// Goal position (m), costmap frame.
  double y = 0.0;
  /// No waypoint qualified under the rule, so the last waypoint (farthest along the plan) was taken.
  bool all_blocked = false;
  /// How the goal was chosen, in words.
  std::string reason;
};

/**
 * Whether the robot at (from_x, from_y) sees the point (x, y) on the costmap: the point's cell is neither blocking
 * under `rule` nor unknown (255), and the Bresenham line from the robot's cell to it crosses no blocking cell once
 * it has left the blocking cells the robot stands in (a robot inside an obstacle's inscribed zone still sees out).
 * False when either point is off the costmap. A cell in the LiDAR's shadow behind an obstacle is not seen: the line
 * to it crosses the obstacle.
 */
bool waypointVisible(const CostmapView& costmap, const BlockingRule& rule, double from_x, double from_y, double x,
                     double y);

/**
 * Picks the SAC goal among the waypoints.
 *
 * kFirstFree: the first waypoint whose own cell does not block. kFirstFreeAfterBlocked: when the verdict is
 * blocked, the first waypoint lying beyond the first blocked stretch of the traced path (distance along the
 * path greater than verdict.blocked_stretch_end) whose own cell does not block; when the path is clear, as
 * kFirstFree. When no waypoint qualifies (every waypoint blocked, or none free beyond the stretch), the goal is
 * the last waypoint, the one farthest along the plan, with all_blocked set: SAC still needs a goal on the
 * costmap, and the far end of the plan is the direction of travel (the obstacle avoidance is SAC's job).
 *
 * kVisible (the robot is verdict.path's first point; only waypoints at most `max_distance` from it count as seen,
 * 0: no limit): on a clear path the farthest waypoint that waypointVisible holds; on a blocked path the farthest one seen beyond the blocked stretch; when none is seen beyond it, the
 * farthest one seen before the first blocked cell while that cell lies farther than `approach_distance` along the
 * path, and otherwise (close to the blocked cell, or nothing seen) the kFirstFreeAfterBlocked goal. A clear path
 * with nothing in sight falls back to kFirstFree.
 */
SacGoal chooseSacGoal(const WaypointSet& waypoints, const ClearanceVerdict& verdict, const CostmapView& costmap,
                      const BlockingRule& rule, SacGoalRule goal_rule, double approach_distance = 1.0,
                      double max_distance = 0.0);

}  // namespace hybrid
}  // namespace hybrid_local_planner
