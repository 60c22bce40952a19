#include "hybrid_local_planner/geometry/plan_utils.h"

#include <algorithm>
#include <cmath>

namespace hybrid_local_planner {
namespace geometry {

double localWindowRadius(const CostmapView& costmap) {
  return std::max(costmap.size_x * costmap.resolution / 2.0, costmap.size_y * costmap.resolution / 2.0);
}

namespace {
double squaredDistance(const Pose2D& robot, const PlanPose& pose) {
  const double dx = robot.x - pose.x;
  const double dy = robot.y - pose.y;
  return dx * dx + dy * dy;
}
}  // namespace

Plan cropPlanToWindow(const Plan& plan, const Pose2D& robot, double radius) {
  const double sq_radius = radius * radius;
  std::size_t i = 0;
  double sq_dist = 0.0;
  while (i < plan.size()) {
    sq_dist = squaredDistance(robot, plan[i]);
    if (sq_dist <= sq_radius) {
      break;
    }
    ++i;
  }
  Plan cropped;
  // The distance tested is always that of the previously kept pose, so the first pose beyond is kept as well.
  while (i < plan.size() && sq_dist <= sq_radius) {
    cropped.push_back(plan[i]);
    sq_dist = squaredDistance(robot, plan[i]);
    ++i;
  }
  return cropped;
}

std::size_t prunePlan(const Pose2D& robot, Plan& local_plan, Plan& global_plan) {
  std::size_t erased = 0;
  while (erased < local_plan.size() && squaredDistance(robot, local_plan[erased]) >= 1.0) {
    ++erased;
  }
  const std::size_t global_erased = std::min(erased, global_plan.size());
  local_plan.erase(local_plan.begin(), local_plan.begin() + static_cast<std::ptrdiff_t>(erased));
  global_plan.erase(global_plan.begin(), global_plan.begin() + static_cast<std::ptrdiff_t>(global_erased));
  return erased;
}

Plan densifyPlan(const Plan& plan, double resolution) {
  Plan out;
  std::size_t source = 0;
  double yaw = plan.empty() ? 0.0 : plan.front().yaw;
  visitDensifiedPlan(plan, resolution, [&](double x, double y) {
    // Inserted poses take the yaw of the pose that ends their segment.
    if (source < plan.size() && x == plan[source].x && y == plan[source].y) {
      yaw = plan[source].yaw;
      ++source;
    } else if (source < plan.size()) {
      yaw = plan[source].yaw;
    }
    out.push_back({x, y, yaw});
    return true;
  });
  return out;
}

double positionDistance(const Pose2D& robot, const PlanPose& pose) {
  return std::hypot(pose.x - robot.x, pose.y - robot.y);
}

}  // namespace geometry
}  // namespace hybrid_local_planner
