#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/hybrid/blocked_filter.h"
#include "hybrid_local_planner/hybrid/classical_planner.h"
#include "hybrid_local_planner/hybrid/clearance.h"
#include "hybrid_local_planner/hybrid/moving_guard.h"
#include "hybrid_local_planner/hybrid/parameters.h"
#include "hybrid_local_planner/hybrid/progress_watchdog.h"
#include "hybrid_local_planner/hybrid/sac_command.h"
#include "hybrid_local_planner/hybrid/sac_goal.h"
#include "hybrid_local_planner/hybrid/sac_guard.h"
#include "hybrid_local_planner/hybrid/waypoints.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {

/// A new plan's goal farther than this from the previous goal is a goal change (m).
constexpr double kGoalChangeDistance = 0.05;

/// A new plan's goal heading differing by more than this from the previous one is a goal change (rad).
constexpr double kGoalChangeYaw = 0.05;

/// Which command was published.
enum class Driver {
  /// The classical planner's (DWA's) command.
  kDwa,
  /// SAC's command (after the guard).
  kSac,
  /// Zero velocity: nothing usable (see the reason).
  kStop,
  /// The moving-obstacle guard's stop or back-off replaced the chosen command (moving_guard).
  kMovingGuard,
};

/// Why the driver was chosen.
enum class ModeReason {
  /// Hybrid: the filtered path is clear, DWA drives.
  kPathClear,
  /// Hybrid: the filtered path is blocked, SAC drives.
  kPathBlocked,
  /// Hybrid: DWA made no progress for stuck_timeout, SAC drives (progress watchdog).
  kStuck,
  /// Forced dwa mode.
  kForcedDwa,
  /// Forced sac mode.
  kForcedSac,
  /// The goal position is reached: the classical planner's stop/rotate phase drives.
  kGoalHandling,
  /// SAC should drive but its answer is unusable: DWA's command (hybrid) or a stop (sac mode) is published.
  kSacFallback,
  /// SAC should drive but the guard's rollout check replaced its command (by DWA's or a stop).
  kGuardReplaced,
  /// No waypoints (plan empty or off the costmap): the path cannot be checked, DWA decides.
  kNoWaypoints,
  /// The cycle's inputs are unusable (NaN pose or velocity, no costmap, no plan): zero velocity.
  kBadInput,
  /// The chosen planner produced no command: zero velocity (kNoWaypoints and kSacFallback keep their reason).
  kNoCommand,
  /// The moving-obstacle guard replaced the chosen command by a stop or a back-off.
  kMovingObstacle,
};

/// SAC's side of one cycle.
struct SacOutcome {
  /// A request was submitted this cycle.
  bool requested = false;
  /// The request (valid when requested; its costmap view only during the cycle).
  SacRequest request;
  /// State of the answer (after the planner's own checks: deadline, finiteness).
  SacStatus status = SacStatus::kNotAsked;
  /// Why it is not ok, or the source's note.
  std::string message;
  /// The answer as received (linear in vx, angular in vth); zero unless a command arrived.
  Velocity2D raw;
  /// What the guard did (valid when status is kOk).
  GuardResult guard;
  /// Wall time from submit() to the return of await() (s), including the time DWA took in between.
  double latency_s = 0.0;
  /// Wall time of await() alone (s): how long the cycle waited for SAC beyond DWA.
  double wait_s = 0.0;
  /// Inference time the source reported (s).
  double inference_time_s = 0.0;
  /// This cycle is the first unusable answer after a usable one (or after start): log it once.
  bool outage_started = false;
  /// This cycle is the first usable answer after an outage.
  bool outage_ended = false;
};

/// Everything one hybrid cycle decided: one value, for publishing, logging, tests and the simulator.
struct HybridDecision {
  /// Cycle number, from 1.
  std::uint64_t cycle = 0;
  /// Time the caller gave (s).
  double time = 0.0;
  /// The published command is a planner's command; false means zero velocity was published (see reason).
  bool valid = false;
  /// The published command.
  Velocity2D command;
  /// Whose command was published.
  Driver driver = Driver::kStop;
  /// Why.
  ModeReason reason = ModeReason::kBadInput;
  /// Why, in words (names the problem when nothing could be planned).
  std::string message;
  /// The configured mode.
  PlannerMode mode = PlannerMode::kHybrid;
  /// The waypoints.
  WaypointSet waypoints;
  /// The unfiltered clearance verdict of this cycle.
  ClearanceVerdict verdict;
  /// The filter after this cycle's verdict.
  FilterState filter;
  /// The progress watchdog after this cycle.
  WatchdogState watchdog;
  /// The path counted as blocked for the switch: filter blocked or watchdog stuck.
  bool path_blocked = false;
  /// The SAC goal.
  SacGoal sac_goal;
  /// The classical planner's command and status.
  ClassicalCommand dwa;
  /// SAC's command and status.
  SacOutcome sac;
  /// What the moving-obstacle guard saw and did (checked only with moving_guard).
  MovingGuardResult moving_guard;
  /// SAC should have driven but did not (answer unusable or replaced by DWA's command).
  bool fallback = false;
  /// Cycles with a fallback since construction.
  std::uint64_t fallback_count = 0;
  /// Cycles in which SAC was asked and the answer was unusable, since construction.
  std::uint64_t sac_failure_count = 0;
};

/**
 * The hybrid local planner without ROS. Each compute() is one cycle:
 * inputs -> waypoints -> clearance verdict -> SAC goal -> SAC request submitted -> classical command ->
 * filter (+ watchdog) -> mode -> SAC answer awaited until the deadline -> guard -> moving-obstacle guard ->
 * published command,
 * all returned as one HybridDecision.
 */
class HybridPlanner {
 public:
  /**
   * @param classical the classical side (non-null)
   * @param params the hybrid's parameters (clamped, see warnings())
   */
  explicit HybridPlanner(std::unique_ptr<ClassicalPlanner> classical, const HybridParameters& params = {});

  /// Validates and applies parameters (the filter and watchdog restart); returns one warning per clamped value,
  /// and one when sac_timeout is not shorter than the classical planner's control period (kept: a simulator may
  /// want to wait).
  std::vector<std::string> setParameters(HybridParameters params);

  /// Parameters in use.
  const HybridParameters& parameters() const { return params_; }

  /// Warnings of the last setParameters.
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The SAC source; nullptr means none (every request is kUnavailable).
  void setSacSource(std::shared_ptr<SacCommandSource> source) { sac_source_ = std::move(source); }

  /// Costmap for the next cycles (valid while they run); passed on to the classical planner.
  void setCostmap(const CostmapView& costmap);

  /// Footprint (robot frame, padded); passed on to the classical planner.
  void setFootprint(const Footprint& footprint);

  /**
   * A new global plan (costmap frame), passed on to the classical planner. The filter history and the watchdog
   * are kept when the goal (last pose) is the previous plan's (within kGoalChangeDistance and kGoalChangeYaw)
   * and reset when it moved or there was no previous plan.
   */
  void setPlan(const Plan& plan);

  /// The current plan re-expressed in the costmap frame (the transform moved); nothing is reset, and the search
  /// for the closest pose goes on from the last cycle's.
  void updatePlan(const Plan& plan);

  /// The stored plan.
  const Plan& plan() const { return plan_; }

  /// One cycle; `now` (s) drives the watchdog. Never throws; bad input gives a zero command with the reason.
  HybridDecision compute(const Pose2D& pose, const Velocity2D& velocity, double now);

  /// Whether the goal is reached (the classical planner's rule).
  bool isGoalReached(const Pose2D& pose, const Velocity2D& velocity);

  /// The classical side.
  ClassicalPlanner& classical() { return *classical_; }

  /// The classical side.
  const ClassicalPlanner& classical() const { return *classical_; }

  /// The filter.
  const BlockedFilter& filter() const { return filter_; }

  /// Cycles with a fallback since construction.
  std::uint64_t fallbackCount() const { return fallback_count_; }

  /// Numbers a cycle the caller could not run (its inputs could not be read) and returns its number, so the
  /// cycles a caller publishes stay numbered one after another.
  std::uint64_t skipCycle() { return ++cycle_; }

 private:
  void resetSwitching();
  std::string checkInputs(const Pose2D& pose, const Velocity2D& velocity) const;
  void askSac(const Pose2D& pose, const Velocity2D& velocity, HybridDecision& decision);
  void awaitSac(const Velocity2D& velocity, const Pose2D& pose, HybridDecision& decision);
  void choose(HybridDecision& decision);
  void guardMovingObstacles(const Pose2D& pose, const Velocity2D& velocity, double now, HybridDecision& decision);
  /// The limits of every command the hybrid publishes: the classical planner's, with the linear range widened down
  /// to sac_min_vel_x, i.e. [min(min_vel_x, sac_min_vel_x), max_vel_x].
  VelocityLimits commandLimits() const;

  std::unique_ptr<ClassicalPlanner> classical_;
  HybridParameters params_;
  std::vector<std::string> warnings_;
  std::shared_ptr<SacCommandSource> sac_source_;
  CostmapView costmap_;
  Footprint footprint_;
  MovingObstacleGuard moving_guard_;
  Plan plan_;
  BlockedFilter filter_;
  ProgressWatchdog watchdog_;
  std::size_t closest_hint_ = 0;      // plan pose closest to the robot in the last cycle
  bool have_closest_hint_ = false;    // false after a new plan
  std::uint64_t cycle_ = 0;
  std::uint64_t fallback_count_ = 0;
  std::uint64_t sac_failure_count_ = 0;
  bool sac_was_usable_ = true;
  SacClock::time_point cycle_start_;
};

/// "dwa", "sac", "stop" or "moving_guard".
const char* driverName(Driver driver);

/// "path_clear", "path_blocked", "stuck", "forced_dwa", "forced_sac", "goal_handling", "sac_fallback",
/// "guard_replaced", "no_waypoints", "bad_input", "no_command" or "moving_obstacle".
const char* modeReasonName(ModeReason reason);

}  // namespace hybrid
}  // namespace hybrid_local_planner
