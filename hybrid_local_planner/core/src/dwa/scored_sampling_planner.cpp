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
  if (best_cost > 0.0) {
    return scoreCheapFirst(trajectory, best_cost);
  }
  return scoreInOrder(trajectory);
}

double ScoredSamplingPlanner::scoreInOrder(const Trajectory& trajectory) const {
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
  }
  return total;
}

namespace {

/// Total of raw scores in the fixed critic order, skipping scale-0 critics, as the planner sums them.
double orderedSum(const std::vector<TrajectoryCritic*>& critics, const std::vector<double>& raw) {
  double total = 0.0;
  for (std::size_t i = 0; i < critics.size(); ++i) {
    const double scale = critics[i]->scale();
    if (scale == 0.0) {
      continue;
    }
    double cost = raw[i];
    if (cost != 0.0) {
      cost *= scale;
    }
    total += cost;
  }
  return total;
}

/// Bound for critic `index`: its partial raw score placed into the ordered sum (later expensive critics still 0).
class OrderedSumBound : public ScoreBound {
 public:
  OrderedSumBound(const std::vector<TrajectoryCritic*>& critics, std::vector<double>& raw, std::size_t index,
                  double best)
      : critics_(critics), raw_(raw), index_(index), best_(best) {}

  bool exceeded(double partial) const override {
    raw_[index_] = partial;
    return orderedSum(critics_, raw_) > best_;
  }

 private:
  const std::vector<TrajectoryCritic*>& critics_;
  std::vector<double>& raw_;
  std::size_t index_;
  double best_;
};

}  // namespace

double ScoredSamplingPlanner::scoreCheapFirst(const Trajectory& trajectory, double best_cost) const {
  // Adding a non-negative term never lowers a floating-point sum, so the ordered sum with some terms still 0 is a
  // lower bound of the full ordered total: above the best, the trajectory cannot win.
  const std::size_t n = critics_.size();
  raw_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const TrajectoryCritic* critic = critics_[i];
    if (critic->scale() == 0.0 || critic->expensive()) {
      continue;
    }
    const double cost = critic->score(trajectory);
    if (cost < 0.0) {
      // Report the code the fixed order would: an earlier expensive critic may fail first.
      for (std::size_t j = 0; j < i; ++j) {
        if (critics_[j]->scale() != 0.0 && critics_[j]->expensive()) {
          const double earlier = critics_[j]->score(trajectory);
          if (earlier < 0.0) {
            return earlier;
          }
        }
      }
      return cost;
    }
    raw_[i] = cost;
  }
  const double lower_bound = orderedSum(critics_, raw_);
  if (lower_bound > best_cost) {
    return lower_bound;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const TrajectoryCritic* critic = critics_[i];
    if (critic->scale() == 0.0 || !critic->expensive()) {
      continue;
    }
    const OrderedSumBound bound(critics_, raw_, i, best_cost);
    const double cost = critic->scoreBounded(trajectory, bound);
    if (cost < 0.0) {
      return cost;
    }
    raw_[i] = cost;
  }
  return orderedSum(critics_, raw_);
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
