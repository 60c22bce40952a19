#pragma once

#include <array>
#include <vector>

#include "hybrid_local_planner/dwa/trajectory_critic.h"
#include "hybrid_local_planner/dwa/trajectory_generator.h"

namespace hybrid_local_planner {
namespace dwa {

/// Cost of one velocity sample, as recorded when all samples are requested.
struct SampleRecord {
  /// The sample (target velocity).
  Float3 sample{};
  /// The velocity its trajectory commands (differs from `sample` only when use_dwa is false).
  Float3 command{};
  /// False when the generator rejected the sample (then cost is -1).
  bool generated = false;
  /// Total cost (negative = invalid); without early exit when recorded.
  double cost = -1.0;
};

/// How the samples of the last search ended.
struct SampleOutcomes {
  /// Samples rejected by the generator (never scored).
  std::size_t rejected = 0;
  /// Samples with a cost ≥ 0.
  std::size_t valid = 0;
  /// Samples per negative code: index k counts code -k (k = 1 … 9).
  std::array<std::size_t, 10> by_code{};
};

/**
 * Generates every sample's trajectory, scores it with the critics in order and keeps the cheapest valid one.
 * Critics with scale 0 are skipped; a negative raw score ends the scoring with that code; once a valid best
 * exists, scoring of a trajectory stops as soon as its partial total exceeds the best. Ties keep the earlier one.
 */
class ScoredSamplingPlanner {
 public:
  /// @param critics critics in evaluation order; not owned, must outlive the planner
  explicit ScoredSamplingPlanner(std::vector<TrajectoryCritic*> critics) : critics_(std::move(critics)) {}

  /// Calls prepare() on every critic (including those with scale 0); false if any fails.
  bool prepare();

  /**
   * Total cost of one trajectory, or a negative code. When best_cost > 0 a trajectory that cannot beat it may get
   * any value above best_cost instead of its full total (cheap critics are then evaluated first, expensive ones
   * last with an early stop). Valid totals are always summed in the fixed critic order, and the code of an
   * invalid trajectory is always that of the first failing critic in that order.
   * @param best_cost current best total (≤ 0: no early exit)
   */
  double scoreTrajectory(const Trajectory& trajectory, double best_cost) const;

  /**
   * Scores every sample of the generator and writes the winner into `best` (cost stays as given when nothing is
   * valid). Does not call prepare().
   * @param all_samples when not null, receives every sample with its full cost (no early exit)
   * @return true when a valid trajectory was found
   */
  bool findBestTrajectory(const TrajectoryGenerator& generator, Trajectory& best,
                          std::vector<SampleRecord>* all_samples);

  /// How the samples of the last findBestTrajectory ended (codes are exact only when nothing was valid or all
  /// samples were recorded, since early exit stops scoring of losers).
  const SampleOutcomes& outcomes() const { return outcomes_; }

  /// The critics in evaluation order.
  const std::vector<TrajectoryCritic*>& critics() const { return critics_; }

 private:
  std::vector<TrajectoryCritic*> critics_;
  double scoreInOrder(const Trajectory& trajectory) const;
  double scoreCheapFirst(const Trajectory& trajectory, double best_cost) const;

  SampleOutcomes outcomes_;
  // Raw scores of the trajectory being scored, per critic (0 for skipped or not yet scored ones).
  mutable std::vector<double> raw_;
  Trajectory candidate_;
  Trajectory leader_;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
