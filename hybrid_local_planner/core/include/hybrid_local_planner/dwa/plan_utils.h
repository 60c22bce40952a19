#pragma once

#include <cmath>
#include <cstddef>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/// Radius of the local window used to crop the plan: half the larger side of the costmap (m).
double localWindowRadius(const CostmapView& costmap);

/**
 * Crops a plan (already in the costmap frame) to the local window, as transformGlobalPlan does: skip poses until
 * the first one within `radius` of the robot, then keep poses while the previous kept one was within the radius,
 * so the first pose beyond the radius is kept too, and stop there. Empty when no pose is within the radius.
 */
Plan cropPlanToWindow(const Plan& plan, const Pose2D& robot, double radius);

/**
 * prune_plan: erases poses from the front of `local_plan` while they are 1 m or more from the robot, and erases
 * as many poses from the front of `global_plan`. Returns the number of poses erased.
 */
std::size_t prunePlan(const Pose2D& robot, Plan& local_plan, Plan& global_plan);

/**
 * Visits the poses of the densified plan (see densifyPlan) in order without storing them; `visit(x, y)` returns
 * false to stop early. Lets a far-away pose be handled without materialising millions of points.
 */
template <typename Visitor>
void visitDensifiedPlan(const Plan& plan, double resolution, Visitor&& visit) {
  if (plan.empty()) {
    return;
  }
  if (!visit(plan.front().x, plan.front().y)) {
    return;
  }
  const double min_sq = resolution * resolution;
  double last_x = plan.front().x;
  double last_y = plan.front().y;
  for (std::size_t i = 1; i < plan.size(); ++i) {
    const double x = plan[i].x;
    const double y = plan[i].y;
    const double sq = (x - last_x) * (x - last_x) + (y - last_y) * (y - last_y);
    if (sq > min_sq) {
      const double steps = std::ceil(std::sqrt(sq) / resolution);
      const double step_x = (x - last_x) / steps;
      const double step_y = (y - last_y) / steps;
      for (double j = 1; j < steps; ++j) {
        if (!visit(last_x + j * step_x, last_y + j * step_y)) {
          return;
        }
      }
    }
    if (!visit(x, y)) {
      return;
    }
    last_x = x;
    last_y = y;
  }
}

/**
 * Densifies a plan for the map grid: between consecutive poses more than `resolution` apart,
 * ceil(dist/resolution) − 1 evenly spaced poses are inserted; they take the later pose's yaw.
 */
Plan densifyPlan(const Plan& plan, double resolution);

/// Euclidean distance between the robot position and a plan pose (m).
double positionDistance(const Pose2D& robot, const PlanPose& pose);

}  // namespace dwa
}  // namespace hybrid_local_planner
