#include "hybrid_local_planner/dwa/scored_sampling_planner.h"

#include <utility>

namespace hybrid_local_planner {
namespace dwa {

bool ScoredSamplingPlanner::prepare() {
  for (TrajectoryCritic* critic : critics_) {
    if (!critic->prepare()) {
      return false;
    }
  }
  return true;
}

double ScoredSamplingPlanner::scoreTrajectory(const Trajectory& trajectory, double best_cost) const {
  double total = 0.0;
  for (const TrajectoryCritic* critic : critics_) {
    const double scale = critic->scale();
    if (scale == 0.0) {
      continue;
    }
    double cost = critic->score(trajectory);
    if (cost < 0.0) {
      return cost;
    }
    if (cost != 0.0) {
      cost *= scale;
    }
    total += cost;
    // Every further term is non-negative, so a partial total above the best can no longer win.
    if (best_cost > 0.0 && total > best_cost) {
      return total;
    }
  }
  return total;
}

bool ScoredSamplingPlanner::findBestTrajectory(const TrajectoryGenerator& generator, Trajectory& best,
                                               std::vector<SampleRecord>* all_samples) {
  double best_cost = -1.0;
  outcomes_ = SampleOutcomes{};
  const std::vector<Float3>& samples = generator.samples();
  if (all_samples != nullptr) {
    all_samples->clear();
    all_samples->reserve(samples.size());
  }
  for (const Float3& sample : samples) {
    const bool generated = generator.generate(sample, candidate_);
    if (!generated) {
      ++outcomes_.rejected;
      if (all_samples != nullptr) {
        all_samples->push_back({sample, sample, false, -1.0});
      }
      continue;
    }
    const double cost = scoreTrajectory(candidate_, all_samples != nullptr ? -1.0 : best_cost);
    candidate_.cost = cost;
    if (cost >= 0.0) {
      ++outcomes_.valid;
    } else {
      const int code = static_cast<int>(-cost);
      ++outcomes_.by_code[code >= 1 && code <= 9 ? code : 0];
    }
    if (all_samples != nullptr) {
      all_samples->push_back({sample, {candidate_.xv, candidate_.yv, candidate_.thetav}, true, cost});
    }
    if (cost >= 0.0 && (best_cost < 0.0 || cost < best_cost)) {
      best_cost = cost;
      std::swap(leader_, candidate_);
    }
  }
  if (best_cost >= 0.0) {
    best.xv = leader_.xv;
    best.yv = leader_.yv;
    best.thetav = leader_.thetav;
    best.time_delta = leader_.time_delta;
    best.cost = best_cost;
    best.points = leader_.points;
    return true;
  }
  return false;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
