#include "hybrid_local_planner/dwa/velocity_samples.h"

#include <algorithm>

namespace hybrid_local_planner {
namespace dwa {

std::vector<double> sampleVelocityAxis(double lo, double hi, int count) {
  std::vector<double> samples;
  if (lo == hi) {
    samples.push_back(lo);
    return samples;
  }
  const int n = std::max(2, count);
  const double step = (hi - lo) / static_cast<double>(n - 1);
  samples.reserve(static_cast<std::size_t>(n) + 1);
  double next = lo;
  for (int j = 0; j < n - 1; ++j) {
    const double current = next;
    next += step;
    samples.push_back(current);
    if (current < 0.0 && next > 0.0) {
      samples.push_back(0.0);
    }
  }
  samples.push_back(hi);
  return samples;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
