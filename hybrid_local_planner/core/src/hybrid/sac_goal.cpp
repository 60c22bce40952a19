#include "hybrid_local_planner/hybrid/sac_goal.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "hybrid_local_planner/geometry/line_cells.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

SacGoal goalAt(const WaypointSet& waypoints, std::size_t i, const std::string& why) {
  SacGoal goal;
  goal.valid = true;
  goal.waypoint_index = i;
  goal.x = waypoints.points[i].x;
  goal.y = waypoints.points[i].y;
  std::ostringstream reason;
  reason << "waypoint " << i + 1 << " of " << waypoints.points.size() << ": " << why;
  goal.reason = reason.str();
  return goal;
}

SacGoal lastWaypoint(const WaypointSet& waypoints, const std::string& why) {
  SacGoal goal;
  goal.valid = true;
  goal.all_blocked = true;
  goal.waypoint_index = waypoints.points.size() - 1;
  goal.x = waypoints.points.back().x;
  goal.y = waypoints.points.back().y;
  goal.reason = why;
  return goal;
}

/// Distance of each waypoint along the traced path (robot -> w1 -> ...); zeros when the verdict has no path.
std::vector<double> distancesAlongPath(const WaypointSet& waypoints, const ClearanceVerdict& verdict) {
  std::vector<double> along(waypoints.points.size(), 0.0);
  if (verdict.path.size() == waypoints.points.size() + 1) {
    double walked = 0.0;
    for (std::size_t i = 0; i < waypoints.points.size(); ++i) {
      walked += std::hypot(verdict.path[i + 1].x - verdict.path[i].x, verdict.path[i + 1].y - verdict.path[i].y);
      along[i] = walked;
    }
  }
  return along;
}

/// The first free waypoint (beyond the blocked stretch when `after_stretch`), or the last waypoint.
SacGoal firstFree(const WaypointSet& waypoints, const ClearanceVerdict& verdict, const CostmapView& costmap,
                  const BlockingRule& rule, bool after_stretch) {
  const std::vector<double> along = distancesAlongPath(waypoints, verdict);
  for (std::size_t i = 0; i < waypoints.points.size(); ++i) {
    const Waypoint& w = waypoints.points[i];
    if (after_stretch && !(along[i] > verdict.blocked_stretch_end)) {
      continue;
    }
    if (!pointBlocked(costmap, rule, w.x, w.y)) {
      return goalAt(waypoints, i, after_stretch ? "the first free one beyond the blocked stretch" : "the first free one");
    }
  }
  return lastWaypoint(waypoints, after_stretch ? "no free waypoint beyond the blocked stretch: the last waypoint"
                                               : "every waypoint is blocked: the last waypoint");
}

SacGoal visibleGoal(const WaypointSet& waypoints, const ClearanceVerdict& verdict, const CostmapView& costmap,
                    const BlockingRule& rule, double approach_distance, double max_distance) {
  if (!verdict.checked || verdict.path.empty()) {
    return firstFree(waypoints, verdict, costmap, rule, false);
  }
  const PathPoint& robot = verdict.path.front();
  const std::vector<double> along = distancesAlongPath(waypoints, verdict);
  // Farthest seen waypoint overall, and farthest seen beyond the blocked stretch.
  bool any_seen = false;
  bool seen_beyond = false;
  std::size_t farthest = 0;
  std::size_t farthest_beyond = 0;
  for (std::size_t i = 0; i < waypoints.points.size(); ++i) {
    const Waypoint& w = waypoints.points[i];
    if (max_distance > 0.0 && std::hypot(w.x - robot.x, w.y - robot.y) > max_distance) {
      continue;
    }
    if (!waypointVisible(costmap, rule, robot.x, robot.y, w.x, w.y)) {
      continue;
    }
    any_seen = true;
    farthest = i;
    if (verdict.blocked && along[i] > verdict.blocked_stretch_end) {
      seen_beyond = true;
      farthest_beyond = i;
    }
  }
  if (!verdict.blocked) {
    return any_seen ? goalAt(waypoints, farthest, "the farthest one in sight")
                    : firstFree(waypoints, verdict, costmap, rule, false);
  }
  if (seen_beyond) {
    return goalAt(waypoints, farthest_beyond, "the farthest one in sight beyond the blocked stretch");
  }
  if (any_seen && along[farthest] <= verdict.blocked_distance && verdict.blocked_distance > approach_distance) {
    return goalAt(waypoints, farthest, "the farthest one in sight before the blocked stretch (still far)");
  }
  return firstFree(waypoints, verdict, costmap, rule, true);
}

}  // namespace

bool waypointVisible(const CostmapView& costmap, const BlockingRule& rule, double from_x, double from_y, double x,
                     double y) {
  unsigned int fx = 0;
  unsigned int fy = 0;
  unsigned int tx = 0;
  unsigned int ty = 0;
  if (!costmap.worldToMap(from_x, from_y, fx, fy) || !costmap.worldToMap(x, y, tx, ty)) {
    return false;
  }
  const std::uint8_t target = costmap.getCost(tx, ty);
  if (target == cost_values::kNoInformation || rule.blocks(target)) {
    return false;
  }
  // Blocking cells the robot starts in (it may stand in an obstacle's inscribed zone) do not hide anything.
  bool leaving_start = true;
  return geometry::visitLineCells(static_cast<int>(fx), static_cast<int>(fy), static_cast<int>(tx),
                                  static_cast<int>(ty), [&](int cx, int cy) {
                                    const bool blocks =
                                        rule.blocks(costmap.getCost(static_cast<unsigned int>(cx), static_cast<unsigned int>(cy)));
                                    if (leaving_start) {
                                      leaving_start = blocks;
                                      return true;
                                    }
                                    return !blocks;
                                  });
}

SacGoal chooseSacGoal(const WaypointSet& waypoints, const ClearanceVerdict& verdict, const CostmapView& costmap,
                      const BlockingRule& rule, SacGoalRule goal_rule, double approach_distance,
                      double max_distance) {
  if (waypoints.points.empty()) {
    SacGoal goal;
    goal.reason = "no waypoints";
    return goal;
  }
  switch (goal_rule) {
    case SacGoalRule::kFirstFree:
      return firstFree(waypoints, verdict, costmap, rule, false);
    case SacGoalRule::kFirstFreeAfterBlocked:
      return firstFree(waypoints, verdict, costmap, rule, verdict.checked && verdict.blocked);
    case SacGoalRule::kVisible:
      return visibleGoal(waypoints, verdict, costmap, rule, approach_distance, max_distance);
  }
  return firstFree(waypoints, verdict, costmap, rule, false);
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
