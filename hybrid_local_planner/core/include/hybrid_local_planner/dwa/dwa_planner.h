#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/map_grid_critic.h"
#include "hybrid_local_planner/dwa/obstacle_critic.h"
#include "hybrid_local_planner/dwa/oscillation_critic.h"
#include "hybrid_local_planner/dwa/parameters.h"
#include "hybrid_local_planner/dwa/scored_sampling_planner.h"
#include "hybrid_local_planner/dwa/trajectory_generator.h"
#include "hybrid_local_planner/dwa/twirling_critic.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/// Outcome of one findBestPath.
struct BestPath {
  /// A trajectory with cost ≥ 0 was found.
  bool valid = false;
  /// Winner's velocity; zero when not valid.
  Velocity2D cmd;
  /// Winner's total cost; -7 when nothing was valid.
  double cost = -7.0;
  /// Winner's points (x, y, θ); empty when not valid.
  std::vector<Float3> points;
  /// Number of velocity samples of the cycle.
  std::size_t sample_count = 0;
  /// Why nothing was valid ("" when valid).
  std::string message;
};

/// Converts a pose to the single-precision triple the planner works with (yaw read through a quaternion).
Float3 toPlannerPose(const Pose2D& pose);

/// Converts a velocity to the single-precision triple the planner works with (ω read through a quaternion).
Float3 toPlannerVelocity(const Velocity2D& velocity);

/**
 * The DWA planner: a trajectory generator and the seven critics in their fixed order (oscillation, obstacle,
 * goal-front, alignment, path, goal, twirling) under a scored sampling planner. It works on a local plan that
 * is already cropped and in the costmap frame; cropping, goal checks and stop/rotate belong to DwaLocalPlanner.
 */
class DwaPlanner {
 public:
  /**
   * @param params validated parameters (see validateParameters)
   * @param sim_period control period in s (1/controller_frequency; 0.05 when unknown)
   */
  DwaPlanner(const DwaParameters& params, double sim_period);

  DwaPlanner(const DwaPlanner&) = delete;
  DwaPlanner& operator=(const DwaPlanner&) = delete;

  /// Applies new (validated) parameters: scales, shifts, obstacle settings, oscillation reset distances.
  void reconfigure(const DwaParameters& params);

  /// Parameters in use.
  const DwaParameters& parameters() const { return params_; }

  /// Sets the control period (s).
  void setSimPeriod(double sim_period) { sim_period_ = sim_period; }

  /// Control period in use (s).
  double simPeriod() const { return sim_period_; }

  /// Costmap to plan on; the view's data must stay valid and unchanged until the next call that plans.
  void setCostmap(const CostmapView& costmap);

  /// Costmap in use.
  const CostmapView& costmap() const { return costmap_; }

  /**
   * Sets the local plan (non-empty, costmap frame) and the footprint for the next cycles: path and goal targets,
   * the nose goal forward_point_distance beyond the plan end along the robot→end direction, and the alignment
   * critic switched off within forward_point_distance·sqrt(cheat_factor) of the plan end.
   */
  void updatePlanAndLocalCosts(const Pose2D& pose, const Plan& local_plan, const Footprint& footprint);

  /// Local plan set by the last updatePlanAndLocalCosts.
  const Plan& localPlan() const { return local_plan_; }

  /**
   * One DWA cycle: samples the window, prepares the critics (distance grids), scores every sample and picks the
   * cheapest valid one, then updates the oscillation flags. Needs a costmap and a local plan.
   * @param all_samples when not null, receives every sample with its full cost
   */
  BestPath findBestPath(const Pose2D& pose, const Velocity2D& velocity, std::vector<SampleRecord>* all_samples = nullptr);

  /**
   * Checks one velocity sample against the critics as prepared by the last cycle (no prepare, no early exit),
   * after resetting the oscillation flags. A rejected sample has no points and counts as valid.
   */
  bool checkTrajectory(const Float3& pose, const Float3& velocity, const Float3& sample);

  /// Prepares the critics on the current costmap and local plan without sampling.
  bool prepareCritics();

  /// True when the distance grids were prepared since the costmap last changed size.
  bool criticsPrepared() const { return critics_prepared_; }

  /// Clears the oscillation flags.
  void resetOscillationFlags() { oscillation_.reset(); }

  /// Oscillation critic (flags).
  const OscillationCritic& oscillation() const { return oscillation_; }

  /// Obstacle critic.
  const ObstacleCritic& obstacle() const { return obstacle_; }

  /// Goal-front critic (local goal moved forward, nose point).
  const MapGridCritic& goalFrontCritic() const { return goal_front_; }

  /// Alignment critic (path, nose point).
  const MapGridCritic& alignmentCritic() const { return alignment_; }

  /// Path critic.
  const MapGridCritic& pathCritic() const { return path_; }

  /// Goal critic.
  const MapGridCritic& goalCritic() const { return goal_; }

  /// How the samples of the last findBestPath ended.
  const SampleOutcomes& lastOutcomes() const { return scorer_.outcomes(); }

  /// Trajectory generator of the last cycle.
  const TrajectoryGenerator& generator() const { return generator_; }

 private:
  void applyScales();
  Float3 localGoal() const;

  DwaParameters params_;
  double sim_period_;
  CostmapView costmap_;
  Plan local_plan_;
  bool alignment_enabled_ = true;
  bool critics_prepared_ = false;

  TrajectoryGenerator generator_;
  std::shared_ptr<MapGrid> path_grid_;
  OscillationCritic oscillation_;
  ObstacleCritic obstacle_;
  MapGridCritic goal_front_;
  MapGridCritic alignment_;
  MapGridCritic path_;
  MapGridCritic goal_;
  TwirlingCritic twirling_;
  ScoredSamplingPlanner scorer_;
  Trajectory result_;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
