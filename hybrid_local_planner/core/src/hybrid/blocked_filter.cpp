#include "hybrid_local_planner/hybrid/blocked_filter.h"

#include <cmath>

namespace hybrid_local_planner {
namespace hybrid {

BlockedFilter::BlockedFilter(int window, double threshold) { configure(window, threshold); }

void BlockedFilter::configure(int window, double threshold) {
  state_.window = window < 1 ? 1 : window;
  state_.threshold = std::isfinite(threshold) && threshold > 0.0 ? (threshold > 1.0 ? 1.0 : threshold) : 1.0;
  reset();
}

const FilterState& BlockedFilter::push(bool blocked) {
  state_.history.push_back(blocked);
  while (state_.history.size() > static_cast<std::size_t>(state_.window)) {
    state_.history.pop_front();
  }
  update();
  return state_;
}

void BlockedFilter::reset() {
  state_.history.clear();
  update();
}

void BlockedFilter::update() {
  int blocked = 0;
  for (bool b : state_.history) {
    blocked += b ? 1 : 0;
  }
  state_.blocked_fraction = static_cast<double>(blocked) / static_cast<double>(state_.window);
  // A hair of slack so that e.g. 2 of 3 meets tau = 2/3 written with rounding.
  state_.blocked = state_.blocked_fraction + 1e-9 >= state_.threshold;
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
