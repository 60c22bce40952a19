#include "hybrid_local_planner/dwa/obstacle_critic.h"

#include <algorithm>
#include <cmath>

#include "hybrid_local_planner/geometry/line_cells.h"

namespace hybrid_local_planner {
namespace dwa {

using geometry::visitLineCells;

void ObstacleCritic::setScalingParams(double max_vel_trans, double max_scaling_factor, double scaling_speed) {
  max_vel_trans_ = max_vel_trans;
  max_scaling_factor_ = max_scaling_factor;
  scaling_speed_ = scaling_speed;
}

double ObstacleCritic::scalingFactor(const Trajectory& t) const {
  const double speed = std::hypot(static_cast<double>(t.xv), static_cast<double>(t.yv));
  if (speed > scaling_speed_) {
    const double ratio = (speed - scaling_speed_) / (max_vel_trans_ - scaling_speed_);
    return max_scaling_factor_ * ratio + 1.0;
  }
  return 1.0;
}

double ObstacleCritic::poseCost(double x, double y, double cos_th, double sin_th, double scale) const {
  const CostmapView& map = *costmap_;
  unsigned int centre_x = 0;
  unsigned int centre_y = 0;
  if (!map.worldToMap(x, y, centre_x, centre_y)) {
    return kCollision;
  }
  const unsigned char centre_cost = map.getCost(centre_x, centre_y);
  double outline_cost = 0.0;
  const std::size_t n = footprint_.size();
  if (n < 3) {
    // Too few points for a polygon: the centre cell stands for the robot.
    if (centre_cost == cost_values::kNoInformation || centre_cost == cost_values::kLethalObstacle ||
        centre_cost == cost_values::kInscribedInflatedObstacle) {
      return kCollision;
    }
    outline_cost = centre_cost;
  } else {
    vertex_cells_x_.resize(n);
    vertex_cells_y_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double fx = scale * footprint_[i].x;
      const double fy = scale * footprint_[i].y;
      const double wx = x + (fx * cos_th - fy * sin_th);
      const double wy = y + (fx * sin_th + fy * cos_th);
      if (!map.worldToMap(wx, wy, vertex_cells_x_[i], vertex_cells_y_[i])) {
        return kCollision;
      }
    }
    unsigned char highest = 0;
    const std::uint8_t* data = map.data;
    const unsigned int size_x = map.size_x;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = (i + 1 == n) ? 0 : i + 1;
      const bool clear = visitLineCells(
          static_cast<int>(vertex_cells_x_[i]), static_cast<int>(vertex_cells_y_[i]),
          static_cast<int>(vertex_cells_x_[j]), static_cast<int>(vertex_cells_y_[j]), [&](int cx, int cy) {
            const unsigned char c = data[static_cast<std::size_t>(cy) * size_x + static_cast<std::size_t>(cx)];
            if (c >= cost_values::kLethalObstacle) {
              return false;
            }
            highest = std::max(highest, c);
            return true;
          });
      if (!clear) {
        return kCollision;
      }
    }
    outline_cost = highest;
  }
  return std::max(outline_cost, static_cast<double>(centre_cost));
}

double ObstacleCritic::score(const Trajectory& t) const {
  struct NeverExceeded : ScoreBound {
    bool exceeded(double) const override { return false; }
  };
  return scoreBounded(t, NeverExceeded{});
}

double ObstacleCritic::scoreBounded(const Trajectory& t, const ScoreBound& bound) const {
  if (footprint_.empty()) {
    return kEmptyFootprint;
  }
  const double scale = scalingFactor(t);
  double cost = 0.0;
  for (std::size_t i = 0; i < t.points.size(); ++i) {
    const Float3& p = t.points[i];
    double cos_th = 0.0;
    double sin_th = 0.0;
    pointHeadingTrig(t, i, cos_th, sin_th);
    const double c = poseCost(p[0], p[1], cos_th, sin_th, scale);
    if (c < 0.0) {
      return c;
    }
    const double updated = sum_scores_ ? cost + c : std::max(cost, c);
    if (updated > cost) {
      cost = updated;
      // The aggregate never decreases, so once it alone makes the trajectory lose, the rest cannot matter.
      if (bound.exceeded(cost)) {
        return cost;
      }
    }
  }
  return cost;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
