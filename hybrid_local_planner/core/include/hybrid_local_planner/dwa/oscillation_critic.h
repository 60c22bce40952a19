#pragma once

#include "hybrid_local_planner/dwa/trajectory_critic.h"

namespace hybrid_local_planner {
namespace dwa {

/// The six "only" restrictions the oscillation critic can hold.
struct OscillationFlags {
  /// Only vx ≥ 0 allowed.
  bool forward_pos_only = false;
  /// Only vx ≤ 0 allowed.
  bool forward_neg_only = false;
  /// Only vy ≥ 0 allowed.
  bool strafe_pos_only = false;
  /// Only vy ≤ 0 allowed.
  bool strafe_neg_only = false;
  /// Only ω ≥ 0 allowed.
  bool rot_pos_only = false;
  /// Only ω ≤ 0 allowed.
  bool rot_neg_only = false;

  /// True when any restriction is active.
  bool any() const {
    return forward_pos_only || forward_neg_only || strafe_pos_only || strafe_neg_only || rot_pos_only || rot_neg_only;
  }
};

/**
 * Forbids reversing a direction of motion the robot just changed, until it has moved oscillation_reset_dist or
 * turned oscillation_reset_angle. Score: -5 for a forbidden sample, 0 otherwise. Its scale stays 1.
 */
class OscillationCritic : public TrajectoryCritic {
 public:
  /// Error code of a forbidden sample.
  static constexpr double kForbidden = -5.0;

  std::string name() const override { return "oscillation"; }
  double score(const Trajectory& trajectory) const override;

  /// Sets the travel distance (m) and rotation (rad) that clear the restrictions.
  void setResetDistances(double distance, double angle);

  /**
   * Updates the flags after a cycle (nothing happens when `winner` is invalid, cost < 0): records the winner's
   * direction per axis (y and θ only when |vx| ≤ min_vel_trans), sets a restriction when a direction flips,
   * remembers the pose where a restriction was set, and clears all flags once the robot is far enough from it.
   */
  void update(const Float3& pose, const Trajectory& winner, double min_vel_trans);

  /// Clears every restriction and every remembered direction.
  void reset();

  /// Current restrictions.
  const OscillationFlags& flags() const { return flags_; }

 private:
  bool setFlags(const Trajectory& winner, double min_vel_trans);

  OscillationFlags flags_;
  bool moved_forward_ = false;
  bool moved_backward_ = false;
  bool strafed_left_ = false;
  bool strafed_right_ = false;
  bool rotated_left_ = false;
  bool rotated_right_ = false;
  Float3 restriction_pose_{};
  double reset_distance_ = 0.05;
  double reset_angle_ = 0.2;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
