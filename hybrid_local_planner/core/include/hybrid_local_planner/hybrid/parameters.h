#pragma once

#include <string>
#include <vector>

namespace hybrid_local_planner {
namespace hybrid {

/// Which planner may drive.
enum class PlannerMode {
  /// The paper's switching: DWA while the filtered path is clear, SAC while it is blocked.
  kHybrid,
  /// DWA always; SAC is not asked.
  kDwa,
  /// SAC always, with the same waypoints and goal choice as the hybrid; DWA still runs for the goal handling.
  kSac,
};

/// How the SAC goal is picked among the waypoints.
enum class SacGoalRule {
  /// The seed's rule: the first waypoint whose cell is not blocked.
  kFirstFree,
  /// The first free waypoint beyond the first blocked stretch of the clearance path (kFirstFree when clear).
  kFirstFreeAfterBlocked,
  /// The farthest waypoint the robot can see (free, known, no blocking cell on the straight line to it, at most
  /// sac_goal_max_distance away); on a
  /// blocked path one seen beyond the blocked stretch, else the farthest seen before it while the blocked cell is
  /// farther than sac_goal_approach_distance, else the kFirstFreeAfterBlocked goal.
  kVisible,
};

/// What replaces a SAC command that the rollout check finds entering a blocked cell.
enum class GuardReplacement {
  /// DWA's command of the same cycle (a stop when DWA has none).
  kDwa,
  /// Zero velocity.
  kStop,
};

/**
 * The hybrid's own parameters (DWA's are dwa::DwaParameters). Names, defaults and ranges are those of
 * parameterDescriptors(); validateParameters() enforces the ranges.
 */
struct HybridParameters {
  /// Which planner may drive: hybrid (switching), dwa or sac (forced).
  PlannerMode mode = PlannerMode::kHybrid;
  /// Number of waypoints taken from the plan. Range [1, 64].
  int num_waypoints = 8;
  /// Arc length between waypoints (m); 0 = automatic: local window radius / num_waypoints, so that the waypoints
  /// span the plan inside the local window (0.375 m on a 6 x 6 m costmap). Range [0, 10].
  double waypoint_spacing = 0.0;
  /// A traced cell blocks the path when its cost is at least this (253: inscribed). Range [1, 254].
  int clearance_cost_threshold = 253;
  /// Unknown cells (255) block the path and cannot hold the SAC goal.
  bool unknown_is_blocked = false;
  /// Number of recent clearance verdicts the filter keeps (n). Range [1, 100].
  int filter_window = 3;
  /// The filtered path is blocked when the blocked fraction of the window reaches this (tau). Range [0.01, 1].
  double filter_threshold = 1.0;
  /// How the SAC goal is picked among the waypoints.
  SacGoalRule sac_goal_rule = SacGoalRule::kVisible;
  /// Rule visible, blocked path, no waypoint seen beyond the blocked stretch: while the first blocked cell lies
  /// farther than this along the path (m), the goal is the farthest waypoint seen before it; closer, the goal is
  /// the first free waypoint beyond the stretch. Range [0, 10].
  double sac_goal_approach_distance = 1.0;
  /// Rule visible: only waypoints at most this far from the robot (straight line, m) are taken as seen; the
  /// shipped model stalls on far goals. 0: no limit. Range [0, 10].
  double sac_goal_max_distance = 0.5;
  /// Time from the start of the cycle until which the SAC answer is awaited (s). Range [0.001, 10].
  double sac_timeout = 0.025;
  /// Smallest linear speed SAC may command (m/s; negative: reversing). The guard holds SAC's linear speed to
  /// [min(min_vel_x, sac_min_vel_x), max_vel_x]: DWA's min_vel_x is a bound of DWA's search (0 on most
  /// differential drives, so DWA never reverses), while SAC was trained to back away from obstacles (the shipped
  /// model's range starts at -0.2 m/s). 0 keeps SAC from reversing. Range [-2, 0].
  double sac_min_vel_x = -0.2;
  /// Simulate the (clamped) SAC command over guard_horizon on the costmap and replace it when the robot centre
  /// would enter a blocked cell.
  bool guard_rollout = false;
  /// Horizon of the rollout check (s). Range [0.05, 5].
  double guard_horizon = 1.0;
  /// What replaces a SAC command that fails the rollout check.
  GuardReplacement guard_replacement = GuardReplacement::kDwa;
  /// Guard every published command against moving obstacles (MovingObstacleGuard): cells lethal now that were
  /// not lethal in the costmap of moving_guard_history before are taken as moving at moving_guard_obstacle_speed,
  /// and a command whose braking path comes within their reach is replaced by a stop or a back-off.
  bool moving_guard = true;
  /// Age of the earlier costmap the current one is compared with (s). Range [0.15, 2].
  double moving_guard_history = 0.4;
  /// A moving cell lies at least this far from every cell lethal in the earlier costmap (m). Range [0, 1].
  double moving_guard_min_shift = 0.15;
  /// Cells farther than this from the robot's earlier pose could not have been seen then and never move (m);
  /// the obstacle layer's obstacle_range less a margin. Range [0.1, 20].
  double moving_guard_sensing_range = 2.4;
  /// Speed a moving obstacle is assumed to have, in any direction (m/s). Range [0, 5].
  double moving_guard_obstacle_speed = 1.5;
  /// Time added to every moment of the braking path: the costmap's age and a margin for an obstacle that keeps
  /// coming after the robot stands (s). Range [0, 3].
  double moving_guard_anticipation = 0.6;
  /// Back away when even braking at once leaves the robot within a moving cell's reach (and the footprint moved
  /// back is clear of lethal cells).
  bool moving_guard_back_off = true;
  /// Speed of backing away (m/s), at most -min(min_vel_x, sac_min_vel_x); no backing away when that is 0.
  /// Range [0.01, 2].
  double moving_guard_back_speed = 0.2;
  /// A moving cell counts only when it lies at least moving_guard_min_shift from every moving cell of the previous
  /// cycle (the obstacle moved on), so a wall face revealed behind a corner does not count.
  bool moving_guard_advance = true;
  /// Let SAC drive when DWA drives and the robot makes no progress along the plan for stuck_timeout.
  bool progress_watchdog = true;
  /// Time without progress along the plan after which the watchdog lets SAC drive (s). Range [0.5, 120].
  double stuck_timeout = 5.0;
  /// Decrease of the remaining plan length that counts as progress (m). Range [0.01, 5].
  double progress_distance = 0.2;
};

/// Kind of value a hybrid parameter holds.
enum class ParameterType {
  /// Real number.
  kDouble,
  /// Integer.
  kInt,
  /// true / false.
  kBool,
  /// One of a list of names; stored as the index into `choices`.
  kChoice,
};

/// Name, type, range, choices and meaning of one hybrid parameter, for validation, bindings and documentation.
struct ParameterDescriptor {
  /// Parameter name (ROS parameter and Python key).
  std::string name;
  /// Value type.
  ParameterType type;
  /// Smallest allowed value (kDouble, kInt).
  double min;
  /// Largest allowed value (kDouble, kInt).
  double max;
  /// Names of the choices (kChoice), in index order.
  std::vector<std::string> choices;
  /// dynamic_reconfigure group: "mode", "waypoints", "clearance", "filter", "sac", "guard", "moving_guard" or
  /// "watchdog".
  std::string group;
  /// One-line meaning.
  std::string meaning;
};

/// Every hybrid parameter, grouped.
const std::vector<ParameterDescriptor>& parameterDescriptors();

/// Finds a parameter by name; nullptr when there is none.
const ParameterDescriptor* findParameter(const std::string& name);

/// Reads a parameter as a double (bools 0/1, choices their index); throws std::invalid_argument for an unknown name.
double getParameter(const HybridParameters& params, const std::string& name);

/// Writes a parameter from a double (ints truncated, bools value != 0, choices the index); no range check.
/// Throws std::invalid_argument for an unknown name.
void setParameter(HybridParameters& params, const std::string& name, double value);

/// Index of `choice` among the descriptor's choices; -1 when it is not one of them.
int choiceIndex(const ParameterDescriptor& descriptor, const std::string& choice);

/// Name of a choice parameter's value ("hybrid", "first_free", ...); throws std::invalid_argument when `name` is
/// not a choice parameter.
std::string choiceName(const HybridParameters& params, const std::string& name);

/**
 * Brings every value into its range and returns one warning per changed value, naming it, its value and what
 * it became. NaN becomes the default; a choice index out of range becomes the default.
 */
std::vector<std::string> validateParameters(HybridParameters& params);

/// "hybrid", "dwa" or "sac".
const char* plannerModeName(PlannerMode mode);

/// "first_free", "first_free_after_blocked" or "visible".
const char* sacGoalRuleName(SacGoalRule rule);

/// "dwa" or "stop".
const char* guardReplacementName(GuardReplacement replacement);

}  // namespace hybrid
}  // namespace hybrid_local_planner
