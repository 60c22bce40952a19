#pragma once

#include <string>

#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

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

  /// Weight of the raw score in the total.
  double scale() const { return scale_; }

  /// Sets the weight of the raw score.
  void setScale(double scale) { scale_ = scale; }

 private:
  double scale_ = 1.0;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
