#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace geometry {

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

/// Axis-aligned world rectangle [min_x, max_x] × [min_y, max_y].
struct WorldBox {
  /// Smallest x (m).
  double min_x;
  /// Largest x (m).
  double max_x;
  /// Smallest y (m).
  double min_y;
  /// Largest y (m).
  double max_y;
};

/// The costmap's area grown by `margin` on every side.
inline WorldBox costmapBox(const CostmapView& costmap, double margin) {
  return {costmap.origin_x - margin, costmap.origin_x + costmap.size_x * costmap.resolution + margin,
          costmap.origin_y - margin, costmap.origin_y + costmap.size_y * costmap.resolution + margin};
}

/**
 * Range of the parameter t ∈ [0, 1] for which (x0 + t·dx, y0 + t·dy) lies inside `box`; false when it never does.
 */
inline bool segmentInBox(double x0, double y0, double dx, double dy, const WorldBox& box, double& t_lo,
                         double& t_hi) {
  t_lo = 0.0;
  t_hi = 1.0;
  const double starts[2] = {x0, y0};
  const double deltas[2] = {dx, dy};
  const double lows[2] = {box.min_x, box.min_y};
  const double highs[2] = {box.max_x, box.max_y};
  for (int axis = 0; axis < 2; ++axis) {
    if (deltas[axis] == 0.0) {
      if (starts[axis] < lows[axis] || starts[axis] > highs[axis]) {
        return false;
      }
      continue;
    }
    double a = (lows[axis] - starts[axis]) / deltas[axis];
    double b = (highs[axis] - starts[axis]) / deltas[axis];
    if (a > b) {
      const double swap = a;
      a = b;
      b = swap;
    }
    t_lo = a > t_lo ? a : t_lo;
    t_hi = b < t_hi ? b : t_hi;
  }
  return t_lo <= t_hi;
}

/**
 * Visits the poses of the densified plan (see densifyPlan) in order without storing them; `visit(x, y)` returns
 * false to stop early.
 *
 * With `box`, a long run of inserted poses lying outside the box is represented by visiting its first pose only:
 * for a visitor to which every pose outside the box means the same ("not on the map"), the outcome is that of the
 * full visit, and a far-away plan pose costs no more than the part of its segment near the map.
 */
template <typename Visitor>
void visitDensifiedPlan(const Plan& plan, double resolution, Visitor&& visit, const WorldBox* box = nullptr) {
  if (plan.empty()) {
    return;
  }
  if (!visit(plan.front().x, plan.front().y)) {
    return;
  }
  // Segments with fewer inserted poses are visited pose by pose.
  constexpr double kShortSegmentSteps = 64.0;
  const double min_sq = resolution * resolution;
  double last_x = plan.front().x;
  double last_y = plan.front().y;
  for (std::size_t i = 1; i < plan.size(); ++i) {
    const double x = plan[i].x;
    const double y = plan[i].y;
    const double sq = (x - last_x) * (x - last_x) + (y - last_y) * (y - last_y);
    // A squared length that overflows is measured again without the square; a length that is itself
    // infinite has no evenly spaced poses to insert.
    const double steps = std::isinf(sq) ? std::ceil(std::hypot(x - last_x, y - last_y) / resolution)
                                        : std::ceil(std::sqrt(sq) / resolution);
    if (sq > min_sq && std::isfinite(steps)) {
      const double step_x = (x - last_x) / steps;
      const double step_y = (y - last_y) / steps;
      double first = 1.0;
      double last = steps - 1.0;
      bool outside_before = false;
      bool outside_after = false;
      if (box != nullptr && steps > kShortSegmentSteps) {
        double t_lo = 0.0;
        double t_hi = 0.0;
        if (segmentInBox(last_x, last_y, x - last_x, y - last_y, *box, t_lo, t_hi)) {
          // Two poses of slack on each side keep rounding from cutting off a pose inside the box.
          first = std::fmax(1.0, std::floor(t_lo * steps) - 2.0);
          last = std::fmin(steps - 1.0, std::ceil(t_hi * steps) + 2.0);
        } else {
          first = steps;
          last = steps - 1.0;
        }
        // Far from the origin the clipped range is rounded to the poses' spacing in doubles; no more
        // poses than fit across the box (with the slack above) can lie in it.
        const double across = std::hypot(box->max_x - box->min_x, box->max_y - box->min_y);
        const double most = std::ceil(across / std::hypot(step_x, step_y)) + 8.0;
        if (last - first + 1.0 > most) {
          last = first + most - 1.0;
        }
        outside_before = first > 1.0;
        outside_after = last < steps - 1.0 && last >= first;
        if (first > last) {
          outside_before = true;  // the whole run of inserted poses lies outside
        }
      }
      if (outside_before && !visit(last_x + step_x, last_y + step_y)) {
        return;
      }
      // An integer count: beyond 2^53 adding 1 to a double no longer changes it.
      const double count = last >= first ? last - first + 1.0 : 0.0;
      for (std::uint64_t k = 0; static_cast<double>(k) < count; ++k) {
        const double j = first + static_cast<double>(k);
        if (!visit(last_x + j * step_x, last_y + j * step_y)) {
          return;
        }
      }
      if (outside_after && !visit(last_x + (last + 1.0) * step_x, last_y + (last + 1.0) * step_y)) {
        return;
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

}  // namespace geometry
}  // namespace hybrid_local_planner
