#include "hybrid_local_planner/hybrid/progress_watchdog.h"

#include <cmath>

namespace hybrid_local_planner {
namespace hybrid {

void ProgressWatchdog::configure(bool enabled, double stuck_timeout, double progress_distance) {
  state_.enabled = enabled;
  stuck_timeout_ = stuck_timeout;
  progress_distance_ = progress_distance;
}

void ProgressWatchdog::reset() {
  const bool enabled = state_.enabled;
  state_ = WatchdogState{};
  state_.enabled = enabled;
  have_reference_ = false;
  plan_changed_ = false;
}

const WatchdogState& ProgressWatchdog::update(double now, double remaining_plan_length, bool counting) {
  if (!state_.enabled || !std::isfinite(now) || !std::isfinite(remaining_plan_length)) {
    return state_;
  }
  if (!have_reference_) {
    have_reference_ = true;
    plan_changed_ = false;
    last_remaining_ = remaining_plan_length;
    mark_time_ = now;
  } else if (plan_changed_) {
    plan_changed_ = false;
    last_remaining_ = remaining_plan_length;
  } else {
    state_.progress_since_mark += last_remaining_ - remaining_plan_length;
    last_remaining_ = remaining_plan_length;
  }
  if (!counting) {
    mark_time_ = now;
    state_.progress_since_mark = 0.0;
    state_.time_without_progress = 0.0;
    state_.stuck = false;
    return state_;
  }
  if (state_.progress_since_mark >= progress_distance_) {
    // Progress: the timer restarts, and a watchdog that had fired releases.
    mark_time_ = now;
    state_.progress_since_mark = 0.0;
    state_.stuck = false;
  }
  state_.time_without_progress = now - mark_time_;
  if (state_.time_without_progress >= stuck_timeout_) {
    if (!state_.stuck) {
      state_.stuck = true;
      ++state_.triggers;
    } else {
      // SAC made no progress either: DWA gets another turn.
      state_.stuck = false;
    }
    mark_time_ = now;
    state_.progress_since_mark = 0.0;
    state_.time_without_progress = 0.0;
  }
  return state_;
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
