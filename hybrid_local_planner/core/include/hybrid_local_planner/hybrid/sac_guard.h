#pragma once

#include <string>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/hybrid/clearance.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// The robot's velocity and acceleration limits that the SAC command is held to (from the DWA parameters).
struct VelocityLimits {
  /// Largest forward speed (m/s).
  double max_vel_x = 0.55;
  /// Smallest forward speed (m/s); negative allows reversing.
  double min_vel_x = 0.0;
  /// Largest |translational speed| (m/s).
  double max_vel_trans = 0.55;
  /// Largest |angular speed| (rad/s).
  double max_vel_theta = 1.0;
  /// Forward acceleration limit (m/s²).
  double acc_lim_x = 2.5;
  /// Angular acceleration limit (rad/s²).
  double acc_lim_theta = 3.2;
};

/// What the guard did to one SAC command.
struct GuardResult {
  /// The command after the guard (vy is always 0: SAC drives a unicycle).
  Velocity2D command;
  /// Some component was changed by the limits.
  bool clamped = false;
  /// The rollout check ran.
  bool rollout_checked = false;
  /// The rollout found a blocked cell and the command was replaced.
  bool replaced = false;
  /// Time along the rollout at which the robot centre enters the blocked cell (s); valid when replaced.
  double collision_time = 0.0;
  /// What was done and why, in words; "" when the command passed unchanged.
  std::string reason;
};

/**
 * Clamps a SAC command to the limits: linear to [min_vel_x, max_vel_x] and |linear| <= max_vel_trans, angular
 * to |angular| <= max_vel_theta, then both to what the acceleration limits allow within one control period
 * from the current velocity (current ± acc_lim · period). When max_vel_x < min_vel_x no speed meets both:
 * linear is the speed between the two nearest zero.
 */
Velocity2D clampToLimits(double linear, double angular, const Velocity2D& current, const VelocityLimits& limits,
                         double period, bool& clamped);

/**
 * Simulates a constant unicycle command from `pose` for `horizon` seconds (steps of at most half a cell and
 * 0.1 rad) and returns the first time at which the robot centre is in a blocking cell other than the one it
 * starts in; a negative value when it never is. Leaving the costmap ends the check (nothing is known there).
 */
double rolloutCollisionTime(const CostmapView& costmap, const BlockingRule& rule, const Pose2D& pose,
                            const Velocity2D& command, double horizon);

/// The guard's settings (from HybridParameters).
struct GuardOptions {
  /// Run the rollout check.
  bool rollout = false;
  /// Rollout horizon (s).
  double horizon = 1.0;
  /// Replace a failing command by DWA's (true) or by a stop (false).
  bool replace_with_dwa = true;
};

/**
 * The SAC command guard: clampToLimits, then (when enabled) the rollout check; a command that enters a blocking
 * cell is replaced by `dwa_command` when replace_with_dwa and `dwa_valid`, otherwise by a stop.
 */
GuardResult guardSacCommand(double linear, double angular, const Velocity2D& current, const Pose2D& pose,
                            const CostmapView& costmap, const BlockingRule& rule, const VelocityLimits& limits,
                            double period, const GuardOptions& options, bool dwa_valid,
                            const Velocity2D& dwa_command);

}  // namespace hybrid
}  // namespace hybrid_local_planner
