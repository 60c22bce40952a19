#pragma once

#include <functional>

#include "hybrid_local_planner/dwa/parameters.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/// Collision check of one velocity sample: (pose, current velocity, sample) → valid.
using TrajectoryCheck = std::function<bool(const Float3& pose, const Float3& velocity, const Float3& sample)>;

/// What the stop/rotate controller did in one cycle.
enum class StopRotateAction {
  /// Heading within tolerance: zero command.
  kArrived,
  /// Still moving: braking with the acceleration limits.
  kStopping,
  /// Stopped (or already rotating): turning in place toward the goal yaw.
  kRotating,
};

/// Result of one stop/rotate cycle.
struct StopRotateCommand {
  /// The command passed its collision check (or no check was needed).
  bool ok = false;
  /// Command to send; zero when not ok.
  Velocity2D cmd;
  /// What the controller did.
  StopRotateAction action = StopRotateAction::kArrived;
};

/**
 * Goal-position logic and the controller used once the goal position is reached: brake within the acceleration
 * limits, then rotate in place to the goal yaw. With latch_xy_goal_tolerance, a reached position stays reached
 * until resetLatching() (a new plan).
 */
class LatchedStopRotateController {
 public:
  /// @param latch_xy_goal_tolerance keep the position reached once it was reached
  explicit LatchedStopRotateController(bool latch_xy_goal_tolerance = false) : latch_(latch_xy_goal_tolerance) {}

  /// Enables or disables latching.
  void setLatchXyGoalTolerance(bool latch) { latch_ = latch; }

  /// Clears the latch (called on every new plan).
  void resetLatching() { latched_ = false; }

  /// Whether the latch is set.
  bool latched() const { return latched_; }

  /// Whether the controller is in its rotate-in-place phase.
  bool rotatingToGoal() const { return rotating_to_goal_; }

  /// True when latched (and latching is on) or within xy_goal_tolerance of the goal; a true result sets the latch.
  bool isPositionReached(const Pose2D& pose, const PlanPose& goal, const DwaParameters& params);

  /**
   * Goal reached: position reached (sets the latch when latching is on), heading within yaw_goal_tolerance, and
   * stopped (|ω| ≤ theta_stopped_vel, |vx|, |vy| ≤ trans_stopped_vel).
   */
  bool isGoalReached(const Pose2D& pose, const Velocity2D& odometry, const PlanPose& goal,
                     const DwaParameters& params);

  /**
   * One cycle once the position is reached.
   * @param pose robot pose
   * @param odometry current velocity from odometry
   * @param goal goal pose (its yaw is the target heading)
   * @param params limits and tolerances
   * @param sim_period control period (s)
   * @param check collision check of the chosen sample
   */
  StopRotateCommand computeVelocityCommands(const Pose2D& pose, const Velocity2D& odometry, const PlanPose& goal,
                                            const DwaParameters& params, double sim_period,
                                            const TrajectoryCheck& check);

 private:
  bool latch_;
  bool latched_ = false;
  bool rotating_to_goal_ = false;
};

/// True when |ω| ≤ theta_stopped_vel and |vx|, |vy| ≤ trans_stopped_vel.
bool isStopped(const Velocity2D& odometry, double theta_stopped_vel, double trans_stopped_vel);

}  // namespace dwa
}  // namespace hybrid_local_planner
