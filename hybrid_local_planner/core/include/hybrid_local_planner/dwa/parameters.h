#pragma once

#include <string>
#include <vector>

namespace hybrid_local_planner {
namespace dwa {

/**
 * Every DWAPlanner.cfg parameter, named, typed and defaulted as there, plus the planner's private parameters
 * that change its behaviour (sum_scores, cheat_factor) and latch_xy_goal_tolerance of the stop/rotate
 * controller. Units are m, s and rad. The cfg ranges are enforced by validateParameters().
 */
struct DwaParameters {
  /// Largest |(vx, vy)| of a sample (m/s); also the full-speed reference of the footprint scaling. Range [0, ∞).
  double max_vel_trans = 0.55;
  /// Samples slower than this in translation and slower than min_vel_theta in rotation are rejected (m/s);
  /// also the "not driving" threshold of the oscillation flags. Range [0, ∞).
  double min_vel_trans = 0.1;
  /// Upper bound of the forward velocity window (m/s).
  double max_vel_x = 0.55;
  /// Lower bound of the forward velocity window (m/s); negative allows reversing.
  double min_vel_x = 0.0;
  /// Upper bound of the sideways velocity window (m/s); 0 for a differential drive.
  double max_vel_y = 0.1;
  /// Lower bound of the sideways velocity window (m/s); 0 for a differential drive.
  double min_vel_y = -0.1;
  /// Bound of |ω| for the angular velocity window (rad/s). Range [0, ∞).
  double max_vel_theta = 1.0;
  /// Minimum rotation speed: rejection rule and rotate-to-goal (rad/s). Range [0, ∞).
  double min_vel_theta = 0.4;
  /// Forward acceleration limit (m/s²). Range [0, 20].
  double acc_lim_x = 2.5;
  /// Sideways acceleration limit (m/s²). Range [0, 20].
  double acc_lim_y = 2.5;
  /// Angular acceleration limit (rad/s²). Range [0, 20].
  double acc_lim_theta = 3.2;
  /// Translational acceleration limit (m/s²); carried but unused by DWA. Range [0, ∞).
  double acc_lim_trans = 0.1;
  /// Erase poses from the front of the plan while they are 1 m or more from the robot.
  bool prune_plan = false;
  /// Distance to the goal position within which it counts as reached (m).
  double xy_goal_tolerance = 0.1;
  /// Heading difference to the goal yaw within which it counts as reached (rad).
  double yaw_goal_tolerance = 0.1;
  /// The robot counts as stopped when |vx| and |vy| are at most this (m/s).
  double trans_stopped_vel = 0.1;
  /// The robot counts as stopped when |ω| is at most this (rad/s).
  double theta_stopped_vel = 0.1;
  /// Simulated horizon of each trajectory (s). Range [0, ∞).
  double sim_time = 1.7;
  /// Translational distance per simulation step (m). Range [0, ∞); 0 is refused (infinite step count).
  double sim_granularity = 0.025;
  /// Angular distance per simulation step (rad). Range [0, ∞); 0 is refused (infinite step count).
  double angular_sim_granularity = 0.1;
  /// Weight of the distance to the path; multiplied by the resolution. Range [0, ∞).
  double path_distance_bias = 0.6;
  /// Weight of the distance to the local goal; multiplied by the resolution. Range [0, ∞).
  double goal_distance_bias = 0.8;
  /// Weight of the obstacle cost; 0 also disables collision checking. Range [0, ∞).
  double occdist_scale = 0.01;
  /// Weight of |ω| of the sample. Range [0, ∞).
  double twirling_scale = 0.0;
  /// Unused by DWA (kept for configuration compatibility) (s). Range [0, ∞).
  double stop_time_buffer = 0.2;
  /// Distance the robot must travel before oscillation flags reset (m). Range [0, ∞).
  double oscillation_reset_dist = 0.05;
  /// Rotation the robot must make before oscillation flags reset (rad). Range [0, ∞).
  double oscillation_reset_angle = 0.2;
  /// Distance of the "nose" point ahead of the robot used by the goal-front and alignment critics (m).
  double forward_point_distance = 0.325;
  /// Speed above which the footprint is scaled up (m/s). Range [0, ∞).
  double scaling_speed = 0.25;
  /// Footprint growth at max_vel_trans: the footprint is (1 + this) times larger. Range [0, ∞).
  double max_scaling_factor = 0.2;
  /// Number of forward velocity samples. Range [1, INT_MAX].
  int vx_samples = 3;
  /// Number of sideways velocity samples. Range [1, INT_MAX].
  int vy_samples = 10;
  /// Number of angular velocity samples. Range [1, INT_MAX].
  int vth_samples = 20;
  /// Dynamic window over one control period with constant velocity (true), or trajectory rollout over sim_time
  /// with continued acceleration (false).
  bool use_dwa = true;
  /// When true, every other value is replaced by its default (the cfg's restore button).
  bool restore_defaults = false;
  /// Private parameter: sum the obstacle cost over the trajectory points instead of taking the maximum.
  bool sum_scores = false;
  /// Private parameter: the alignment critic is off within forward_point_distance·sqrt(cheat_factor) of the
  /// local plan end.
  double cheat_factor = 1.0;
  /// Stop/rotate controller: once the goal position is reached, keep it reached until the next plan.
  bool latch_xy_goal_tolerance = false;
};

/// Kind of value a parameter holds.
enum class ParameterType { kDouble, kInt, kBool };

/// Name, type, default, range and meaning of one parameter, for validation, bindings and documentation.
struct ParameterDescriptor {
  /// Name as in DWAPlanner.cfg (or the private parameter name).
  const char* name;
  /// Value type.
  ParameterType type;
  /// Smallest allowed value (-inf when unbounded); unused for bool.
  double min;
  /// Largest allowed value (+inf when unbounded); unused for bool.
  double max;
  /// One-line meaning.
  const char* meaning;
};

/// All parameters in cfg order followed by the private ones.
const std::vector<ParameterDescriptor>& parameterDescriptors();

/// Finds a parameter by name; nullptr when there is none.
const ParameterDescriptor* findParameter(const std::string& name);

/// Reads a parameter as a double (bools as 0/1); throws std::invalid_argument for an unknown name.
double getParameter(const DwaParameters& params, const std::string& name);

/// Writes a parameter from a double (ints are truncated toward zero, bools are value != 0); no range check.
/// Throws std::invalid_argument for an unknown name.
void setParameter(DwaParameters& params, const std::string& name, double value);

/**
 * Brings every value into its cfg range, as the dynamic_reconfigure server does, and returns one warning per
 * changed value, naming it. Beyond the cfg: NaN becomes the default, and sim_granularity or
 * angular_sim_granularity of 0 becomes the default (a zero step length has no finite step count).
 * restore_defaults = true replaces everything with the defaults (and is cleared).
 */
std::vector<std::string> validateParameters(DwaParameters& params);

}  // namespace dwa
}  // namespace hybrid_local_planner
