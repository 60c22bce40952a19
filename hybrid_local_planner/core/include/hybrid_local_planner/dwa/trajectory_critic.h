#pragma once

#include <string>

#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/// Tells a critic whether its partial score already makes the trajectory lose, so it may stop scoring early.
class ScoreBound {
 public:
  virtual ~ScoreBound() = default;

  /// True when a raw score of at least `partial` would make the trajectory's total exceed the best total so far.
  virtual bool exceeded(double partial) const = 0;
};

/**
 * One term of the DWA cost. A critic scores a trajectory with a raw value: negative means the trajectory is
 * invalid (an error code), otherwise the value is multiplied by scale() and added to the total. A critic with
 * scale 0 is skipped entirely by the scoring planner.
 */
class TrajectoryCritic {
 public:
  virtual ~TrajectoryCritic() = default;

  /// Short name used in messages.
  virtual std::string name() const = 0;

  /// Per-cycle preparation before any trajectory is scored; false aborts the cycle.
  virtual bool prepare() { return true; }

  /// Raw score of one trajectory: negative error code or a non-negative cost.
  virtual double score(const Trajectory& trajectory) const = 0;

  /// True for a critic that is costly to evaluate; the scoring planner evaluates it after the cheap ones when an
  /// early exit is possible (the total is still summed in the fixed critic order).
  virtual bool expensive() const { return false; }

  /**
   * Raw score with an early stop: a critic whose score only grows while it is computed may call
   * bound.exceeded(partial) and, when it returns true, return `partial` (a lower bound of its score) at once.
   * Negative codes are returned as from score(). The default scores fully.
   */
  virtual double scoreBounded(const Trajectory& trajectory, const ScoreBound& bound) const {
    (void)bound;
    return score(trajectory);
  }

  /// Weight of the raw score in the total.
  double scale() const { return scale_; }

  /// Sets the weight of the raw score.
  void setScale(double scale) { scale_ = scale; }

 private:
  double scale_ = 1.0;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
