#pragma once

namespace hybrid_local_planner {
namespace hybrid {

/// What the watchdog reports after a cycle.
struct WatchdogState {
  /// The watchdog is enabled.
  bool enabled = false;
  /// The watchdog holds the path as blocked: SAC drives until progress resumes.
  bool stuck = false;
  /// Time since the last progress while DWA drove (s).
  double time_without_progress = 0.0;
  /// Net decrease of the remaining plan length since the last progress mark (m).
  double progress_since_mark = 0.0;
  /// Number of times the watchdog has fired since the last reset.
  int triggers = 0;
};

/**
 * Progress watchdog (beyond the paper): DWA can fail where the path is clear (turning in place at a wall);
 * when DWA drives and the remaining plan length has not decreased by progress_distance for stuck_timeout, the
 * watchdog fires and holds the path as blocked. It releases when the robot has progressed by progress_distance
 * since firing, or when another stuck_timeout passes without progress (DWA gets another turn).
 *
 * Progress is the net decrease of the remaining plan length summed over cycles; when the plan is replaced the
 * sum continues from the new plan's length (a replan's jump is not progress). Time only runs while DWA drives
 * with the path clear; while the goal is being approached by the stop/rotate controller nothing is counted.
 */
class ProgressWatchdog {
 public:
  /// Sets the options; keeps the state.
  void configure(bool enabled, double stuck_timeout, double progress_distance);

  /// Forgets all progress and time (goal change, mode change).
  void reset();

  /// Marks that the plan was replaced: the next cycle's remaining length is the new reference.
  void notePlanChanged() { plan_changed_ = true; }

  /**
   * One cycle.
   * @param now time (s); a non-finite value leaves the state unchanged
   * @param remaining_plan_length plan length from the pose closest to the robot to the end (m)
   * @param counting true when the watchdog should count time: DWA drives on a clear path, or the watchdog is
   *        itself holding the path as blocked; false resets the timer (SAC drives for the filter, goal handling)
   */
  const WatchdogState& update(double now, double remaining_plan_length, bool counting);

  /// The current state.
  const WatchdogState& state() const { return state_; }

 private:
  WatchdogState state_;
  double stuck_timeout_ = 5.0;
  double progress_distance_ = 0.2;
  bool have_reference_ = false;
  bool plan_changed_ = false;
  double last_remaining_ = 0.0;
  double mark_time_ = 0.0;
};

}  // namespace hybrid
}  // namespace hybrid_local_planner
