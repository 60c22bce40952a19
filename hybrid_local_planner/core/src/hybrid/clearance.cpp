#include "hybrid_local_planner/hybrid/clearance.h"

#include <algorithm>
#include <cmath>

#include "hybrid_local_planner/geometry/line_cells.h"

namespace hybrid_local_planner {
namespace hybrid {

bool pointBlocked(const CostmapView& costmap, const BlockingRule& rule, double x, double y) {
  unsigned int mx = 0;
  unsigned int my = 0;
  if (!costmap.worldToMap(x, y, mx, my)) {
    return false;
  }
  return rule.blocks(costmap.getCost(mx, my));
}

ClearanceVerdict checkClearance(const CostmapView& costmap, const Pose2D& robot, const WaypointSet& waypoints,
                                const BlockingRule& rule) {
  ClearanceVerdict verdict;
  unsigned int rx = 0;
  unsigned int ry = 0;
  if (waypoints.points.empty() || costmap.empty() || !costmap.worldToMap(robot.x, robot.y, rx, ry)) {
    return verdict;
  }
  verdict.checked = true;
  verdict.path.push_back({robot.x, robot.y});
  for (const Waypoint& w : waypoints.points) {
    verdict.path.push_back({w.x, w.y});
  }
  for (std::size_t i = 1; i < verdict.path.size(); ++i) {
    verdict.path_length += std::hypot(verdict.path[i].x - verdict.path[i - 1].x, verdict.path[i].y - verdict.path[i - 1].y);
  }

  bool in_stretch = false;
  bool stretch_done = false;
  double walked = 0.0;
  unsigned int from_x = rx;
  unsigned int from_y = ry;
  for (std::size_t s = 0; s + 1 < verdict.path.size() && !stretch_done; ++s) {
    const PathPoint& a = verdict.path[s];
    const PathPoint& b = verdict.path[s + 1];
    unsigned int to_x = 0;
    unsigned int to_y = 0;
    if (!costmap.worldToMap(b.x, b.y, to_x, to_y)) {
      break;
    }
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double sq_length = dx * dx + dy * dy;
    const double length = std::sqrt(sq_length);
    geometry::visitLineCells(static_cast<int>(from_x), static_cast<int>(from_y), static_cast<int>(to_x),
                             static_cast<int>(to_y), [&](int cx, int cy) {
                               ++verdict.cells_traced;
                               const auto mx = static_cast<unsigned int>(cx);
                               const auto my = static_cast<unsigned int>(cy);
                               const std::uint8_t cost = costmap.getCost(mx, my);
                               if (!rule.blocks(cost)) {
                                 if (in_stretch) {
                                   stretch_done = true;
                                   return false;
                                 }
                                 return true;
                               }
                               double wx = 0.0;
                               double wy = 0.0;
                               costmap.mapToWorld(mx, my, wx, wy);
                               double t = sq_length > 0.0 ? ((wx - a.x) * dx + (wy - a.y) * dy) / sq_length : 0.0;
                               t = std::min(1.0, std::max(0.0, t));
                               const double distance = walked + t * length;
                               if (!verdict.blocked) {
                                 verdict.blocked = true;
                                 verdict.first_blocked = {wx, wy};
                                 verdict.blocked_distance = distance;
                                 verdict.blocked_cost = cost;
                                 verdict.blocked_segment = s;
                                 in_stretch = true;
                               }
                               verdict.blocked_stretch_end = std::max(verdict.blocked_stretch_end, distance);
                               return true;
                             });
    walked += length;
    from_x = to_x;
    from_y = to_y;
  }
  return verdict;
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
