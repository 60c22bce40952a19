#pragma once

#include <cstddef>
#include <deque>

namespace hybrid_local_planner {
namespace hybrid {

/// What the filter holds after a verdict.
struct FilterState {
  /// Recent verdicts, oldest first (true = blocked); at most `window` of them.
  std::deque<bool> history;
  /// Number of verdicts the window holds when full (n).
  int window = 3;
  /// Blocked fraction at which the filtered path counts as blocked (tau).
  double threshold = 1.0;
  /// Blocked verdicts in the history divided by the window size (missing verdicts count as clear).
  double blocked_fraction = 0.0;
  /// The filtered path counts as blocked: blocked_fraction >= threshold.
  bool blocked = false;
};

/**
 * The seed's filter over the last n clearance verdicts: the path counts as blocked when the fraction of blocked
 * verdicts among the last n is at least tau (n = 3, tau = 1: three blocked verdicts in a row). The fraction is
 * taken over the full window, so after a reset n·tau blocked verdicts are needed again.
 *
 * On a new plan with the same goal the history is kept (move_base replans while driving, and the verdicts are
 * about the same stretch of space); on a goal change the owner calls reset(), as the verdicts were about a path
 * to somewhere else.
 */
class BlockedFilter {
 public:
  /// @param window n, at least 1 (smaller values become 1); @param threshold tau in (0, 1]
  explicit BlockedFilter(int window = 3, double threshold = 1.0);

  /// Sets n and tau and clears the history.
  void configure(int window, double threshold);

  /// Adds a verdict (dropping the oldest beyond n) and returns the state.
  const FilterState& push(bool blocked);

  /// Clears the history: the path counts as clear until n·tau blocked verdicts arrive.
  void reset();

  /// The current state.
  const FilterState& state() const { return state_; }

  /// Whether the filtered path counts as blocked.
  bool blocked() const { return state_.blocked; }

 private:
  void update();

  FilterState state_;
};

}  // namespace hybrid
}  // namespace hybrid_local_planner
