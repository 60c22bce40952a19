#include "hybrid_local_planner/hybrid/waypoints.h"

#include <cmath>
#include <sstream>

#include "hybrid_local_planner/geometry/plan_utils.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

bool onCostmap(const CostmapView& costmap, double x, double y) {
  unsigned int mx = 0;
  unsigned int my = 0;
  return costmap.worldToMap(x, y, mx, my);
}

/// Fraction of segment a -> b inside the costmap before it leaves it; the costmap's far edges are exclusive, so
/// the box is shrunk by a hair to keep the exit point on a cell.
double insideFraction(const CostmapView& costmap, const PlanPose& a, const PlanPose& b) {
  const geometry::WorldBox box = geometry::costmapBox(costmap, -1e-9 * costmap.resolution);
  double t_lo = 0.0;
  double t_hi = 0.0;
  if (!geometry::segmentInBox(a.x, a.y, b.x - a.x, b.y - a.y, box, t_lo, t_hi)) {
    return 0.0;
  }
  return t_hi;
}

}  // namespace

double defaultWaypointSpacing(const CostmapView& costmap, int num_waypoints) {
  return geometry::localWindowRadius(costmap) / static_cast<double>(num_waypoints < 1 ? 1 : num_waypoints);
}

WaypointSet generateWaypoints(const Plan& plan, const Pose2D& robot, const CostmapView& costmap, int num_waypoints,
                              double spacing, std::size_t search_from, double search_length) {
  WaypointSet out;
  const std::size_t count = static_cast<std::size_t>(num_waypoints < 1 ? 1 : num_waypoints);
  out.spacing = spacing > 0.0 ? spacing : defaultWaypointSpacing(costmap, num_waypoints);
  if (plan.empty()) {
    out.message = "the global plan is empty";
    return out;
  }
  if (costmap.empty()) {
    out.message = "no costmap";
    return out;
  }
  const std::size_t first = search_from < plan.size() ? search_from : 0;
  std::size_t closest = first;
  double best = INFINITY;
  double searched = 0.0;
  for (std::size_t i = first; i < plan.size(); ++i) {
    if (i > first) {
      searched += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
      if (searched > search_length) {
        break;
      }
    }
    const double dx = plan[i].x - robot.x;
    const double dy = plan[i].y - robot.y;
    const double sq = dx * dx + dy * dy;
    if (sq < best) {
      best = sq;
      closest = i;
    }
  }
  out.closest_index = closest;
  if (!onCostmap(costmap, plan[closest].x, plan[closest].y)) {
    std::ostringstream message;
    message << "the plan pose closest to the robot, (" << plan[closest].x << ", " << plan[closest].y
            << "), lies off the local costmap";
    out.message = message.str();
    return out;
  }
  for (std::size_t i = closest + 1; i < plan.size(); ++i) {
    out.remaining_plan_length += std::hypot(plan[i].x - plan[i - 1].x, plan[i].y - plan[i - 1].y);
  }

  double walked = 0.0;  // arc length at the start of the current segment
  double next = out.spacing;
  for (std::size_t j = closest; j + 1 < plan.size() && out.points.size() < count; ++j) {
    const PlanPose& a = plan[j];
    const PlanPose& b = plan[j + 1];
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length <= 0.0) {
      continue;
    }
    const double yaw = std::atan2(b.y - a.y, b.x - a.x);
    const bool leaves = !onCostmap(costmap, b.x, b.y);
    const double usable = leaves ? length * insideFraction(costmap, a, b) : length;
    while (out.points.size() < count && next <= walked + usable) {
      const double t = (next - walked) / length;
      out.points.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), yaw, next});
      next += out.spacing;
    }
    if (leaves) {
      if (out.points.size() < count) {
        const double t = usable / length;
        const double x = a.x + t * (b.x - a.x);
        const double y = a.y + t * (b.y - a.y);
        const double last_x = out.points.empty() ? plan[closest].x : out.points.back().x;
        const double last_y = out.points.empty() ? plan[closest].y : out.points.back().y;
        if (std::hypot(x - last_x, y - last_y) > 1e-6 && onCostmap(costmap, x, y)) {
          out.points.push_back({x, y, yaw, walked + usable});
        }
        out.end = WaypointEnd::kCostmapEdge;
      }
      return out;
    }
    walked += length;
  }
  if (out.points.size() < count) {
    const PlanPose& goal = plan.back();
    while (out.points.size() < count) {
      out.points.push_back({goal.x, goal.y, goal.yaw, walked});
    }
    out.end = WaypointEnd::kGoal;
  }
  return out;
}

const char* waypointEndName(WaypointEnd end) {
  switch (end) {
    case WaypointEnd::kFull:
      return "full";
    case WaypointEnd::kGoal:
      return "goal";
    case WaypointEnd::kCostmapEdge:
      return "costmap_edge";
  }
  return "unknown";
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
