#include "hybrid_local_planner/dwa/twirling_critic.h"

#include <cmath>

namespace hybrid_local_planner {
namespace dwa {

double TwirlingCritic::score(const Trajectory& trajectory) const {
  return std::fabs(static_cast<double>(trajectory.thetav));
}

}  // namespace dwa
}  // namespace hybrid_local_planner
