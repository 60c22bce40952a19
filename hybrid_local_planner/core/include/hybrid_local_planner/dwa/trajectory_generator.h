#pragma once

#include <vector>

#include "hybrid_local_planner/dwa/parameters.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/**
 * Builds the dynamic window and the velocity samples of one cycle, and simulates each sample forward.
 * Everything the real planner keeps in single precision (pose, velocity, window bounds, acceleration limits,
 * samples, points) is kept as float here, so step counts and points agree to the bit.
 */
class TrajectoryGenerator {
 public:
  /// Largest number of simulation steps of one trajectory; a sample needing more is rejected.
  static constexpr double kMaxSteps = 1.0e6;

  /**
   * Sets the state and limits of this cycle and computes the samples.
   * @param pose robot pose (x, y, yaw) in the costmap frame
   * @param velocity current robot velocity (vx, vy, ω) in the robot frame
   * @param goal last pose of the local plan (used only when use_dwa is false)
   * @param params limits and simulation settings (already validated)
   * @param sim_period control period (s), the window width when use_dwa is true
   */
  void initialise(const Float3& pose, const Float3& velocity, const Float3& goal, const DwaParameters& params,
                  double sim_period);

  /// Samples of this cycle in generation order (x outermost, then y, then θ).
  const std::vector<Float3>& samples() const { return samples_; }

  /// Window bounds of this cycle: lower (vx, vy, ω).
  const Float3& windowMin() const { return window_min_; }

  /// Window bounds of this cycle: upper (vx, vy, ω).
  const Float3& windowMax() const { return window_max_; }

  /**
   * Simulates one sample from the pose and velocity given to initialise().
   * @param sample target velocity
   * @param trajectory output; its points are replaced, its cost set to -1
   * @return false when the sample is rejected (too slow in both senses, faster than max_vel_trans, or no steps)
   */
  bool generate(const Float3& sample, Trajectory& trajectory) const;

  /// Number of steps a sample would be simulated with; 0 when it has none.
  int stepCount(const Float3& sample) const;

 private:
  Float3 pose_{};
  Float3 velocity_{};
  Float3 acc_limits_{};
  DwaParameters params_;
  Float3 window_min_{};
  Float3 window_max_{};
  std::vector<Float3> samples_;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
