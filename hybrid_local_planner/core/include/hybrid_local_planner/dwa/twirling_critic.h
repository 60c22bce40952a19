#pragma once

#include "hybrid_local_planner/dwa/trajectory_critic.h"

namespace hybrid_local_planner {
namespace dwa {

/// Penalises rotation: the score is |ω| of the trajectory's commanded velocity. Scale: twirling_scale.
class TwirlingCritic : public TrajectoryCritic {
 public:
  std::string name() const override { return "twirling"; }
  double score(const Trajectory& trajectory) const override;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
