#include "hybrid_local_planner/hybrid/sac_goal.h"

#include <cmath>
#include <sstream>
#include <vector>

namespace hybrid_local_planner {
namespace hybrid {

SacGoal chooseSacGoal(const WaypointSet& waypoints, const ClearanceVerdict& verdict, const CostmapView& costmap,
                      const BlockingRule& rule, SacGoalRule goal_rule) {
  SacGoal goal;
  if (waypoints.points.empty()) {
    goal.reason = "no waypoints";
    return goal;
  }
  const bool after_stretch = goal_rule == SacGoalRule::kFirstFreeAfterBlocked && verdict.checked && verdict.blocked;
  // Distance of each waypoint along the traced path (robot -> w1 -> ...).
  std::vector<double> along(waypoints.points.size(), 0.0);
  if (verdict.path.size() == waypoints.points.size() + 1) {
    double walked = 0.0;
    for (std::size_t i = 0; i < waypoints.points.size(); ++i) {
      walked += std::hypot(verdict.path[i + 1].x - verdict.path[i].x, verdict.path[i + 1].y - verdict.path[i].y);
      along[i] = walked;
    }
  }
  for (std::size_t i = 0; i < waypoints.points.size(); ++i) {
    const Waypoint& w = waypoints.points[i];
    if (after_stretch && !(along[i] > verdict.blocked_stretch_end)) {
      continue;
    }
    if (!pointBlocked(costmap, rule, w.x, w.y)) {
      goal.valid = true;
      goal.waypoint_index = i;
      goal.x = w.x;
      goal.y = w.y;
      std::ostringstream reason;
      reason << "waypoint " << i + 1 << " of " << waypoints.points.size()
             << (after_stretch ? ": the first free one beyond the blocked stretch" : ": the first free one");
      goal.reason = reason.str();
      return goal;
    }
  }
  const Waypoint& last = waypoints.points.back();
  goal.valid = true;
  goal.all_blocked = true;
  goal.waypoint_index = waypoints.points.size() - 1;
  goal.x = last.x;
  goal.y = last.y;
  goal.reason = after_stretch ? "no free waypoint beyond the blocked stretch: the last waypoint"
                              : "every waypoint is blocked: the last waypoint";
  return goal;
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
