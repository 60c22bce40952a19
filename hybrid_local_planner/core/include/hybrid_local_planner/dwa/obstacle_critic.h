#pragma once

#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/trajectory_critic.h"

namespace hybrid_local_planner {
namespace dwa {

/**
 * Collision and proximity cost. At every trajectory point the footprint, scaled up with the trajectory's speed,
 * is placed on the costmap; its outline (not its interior) must not touch a lethal or unknown cell and must lie on
 * the map. The point cost is the larger of the highest outline cost and the centre cell's cost; the trajectory
 * cost is the maximum over the points, or their sum with sum_scores.
 */
class ObstacleCritic : public TrajectoryCritic {
 public:
  /// A footprint outline touches a lethal or unknown cell, or the footprint or its centre leaves the map.
  static constexpr double kCollision = -6.0;
  /// The footprint polygon is empty.
  static constexpr double kEmptyFootprint = -9.0;

  std::string name() const override { return "obstacle"; }
  double score(const Trajectory& trajectory) const override;
  bool expensive() const override { return true; }
  double scoreBounded(const Trajectory& trajectory, const ScoreBound& bound) const override;

  /// Costmap to check against; must outlive the scoring.
  void setCostmap(const CostmapView* costmap) { costmap_ = costmap; }

  /// Footprint polygon in the robot frame (already padded).
  void setFootprint(const Footprint& footprint) { footprint_ = footprint; }

  /// Footprint polygon in use.
  const Footprint& footprint() const { return footprint_; }

  /// Speed-scaling settings: full speed, growth at full speed, and the speed where growth starts.
  void setScalingParams(double max_vel_trans, double max_scaling_factor, double scaling_speed);

  /// Sum the point costs instead of taking their maximum.
  void setSumScores(bool sum_scores) { sum_scores_ = sum_scores; }

  /// Footprint scale factor of a trajectory: 1 up to scaling_speed, then growing linearly with its speed.
  double scalingFactor(const Trajectory& trajectory) const;

  /// Cost of the footprint scaled by `scale` at position (x, y) with heading given by its cos and sin:
  /// kCollision or a cost in [0, 254].
  double poseCost(double x, double y, double cos_th, double sin_th, double scale) const;

 private:
  const CostmapView* costmap_ = nullptr;
  Footprint footprint_;
  double max_vel_trans_ = 0.55;
  double max_scaling_factor_ = 0.2;
  double scaling_speed_ = 0.25;
  bool sum_scores_ = false;
  // Per-pose scratch space for the outline vertex cells.
  mutable std::vector<unsigned int> vertex_cells_x_;
  mutable std::vector<unsigned int> vertex_cells_y_;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
