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
 * Picks the SAC goal among the waypoints.
 *
 * kFirstFree: the first waypoint whose own cell does not block. kFirstFreeAfterBlocked: when the verdict is
 * blocked, the first waypoint lying beyond the first blocked stretch of the traced path (distance along the
 * path greater than verdict.blocked_stretch_end) whose own cell does not block; when the path is clear, as
 * kFirstFree. When no waypoint qualifies (every waypoint blocked, or none free beyond the stretch), the goal is
 * the last waypoint, the one farthest along the plan, with all_blocked set: SAC still needs a goal on the
 * costmap, and the far end of the plan is the direction of travel (the obstacle avoidance is SAC's job).
 */
SacGoal chooseSacGoal(const WaypointSet& waypoints, const ClearanceVerdict& verdict, const CostmapView& costmap,
                      const BlockingRule& rule, SacGoalRule goal_rule);

}  // namespace hybrid
}  // namespace hybrid_local_planner
