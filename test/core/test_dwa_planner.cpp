#include <gtest/gtest.h>

#include "hybrid_local_planner/dwa/dwa_planner.h"
#include "hybrid_local_planner/dwa/scored_sampling_planner.h"
#include "test_support.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

using testing_support::squareFootprint;
using testing_support::straightPlan;
using testing_support::TestCostmap;

/// Parameters whose window is the single sample (vx, 0, 0): no acceleration, diff drive, 1 s horizon.
DwaParameters singleSampleParams() {
  DwaParameters p;
  p.acc_lim_x = 0.0;
  p.acc_lim_y = 0.0;
  p.acc_lim_theta = 0.0;
  p.min_vel_y = 0.0;
  p.max_vel_y = 0.0;
  p.sim_time = 1.0;
  p.sim_granularity = 0.1;
  return p;
}

TEST(DwaPlanner, TotalCostIsTheWeightedSumOfCritics) {
  // 2 x 2 m free map at 0.1 m; plan along y = 1.05 from x = 0.05 to 1.95; robot at (0.55, 1.05) moving at 0.5.
  TestCostmap map(20, 20, 0.1);
  DwaPlanner planner(singleSampleParams(), 0.05);
  planner.setCostmap(map.view);
  const Pose2D pose{0.55, 1.05, 0.0};
  planner.updatePlanAndLocalCosts(pose, straightPlan(0.05, 1.95, 1.05, 0.05), squareFootprint(0.1));
  const BestPath best = planner.findBestPath(pose, {0.5, 0.0, 0.0});
  ASSERT_TRUE(best.valid) << best.message;
  EXPECT_EQ(best.sample_count, 1u);
  // 5 points (dt 0.2) ending at x = 0.95 → cell 9, on the path (0) and 10 cells from the local goal (cell 19).
  // The nose is 0.325 ahead: x = 1.275 → cell 12, on the path (alignment 0) and 7 cells from the front goal, which
  // is the last in-map pose (1.95 → cell 19) since the moved end (2.275) is off the map.
  // Obstacle cost 0 on a free map. Total = 0.08·7 + 0.06·0 + 0.06·0 + 0.08·10 = 1.36.
  EXPECT_NEAR(best.cost, 1.36, 1e-12);
  ASSERT_EQ(best.points.size(), 5u);
  EXPECT_NEAR(best.points.back()[0], 0.95, 1e-6);
  EXPECT_FLOAT_EQ(static_cast<float>(best.cmd.vx), 0.5f);
}

TEST(DwaPlanner, AlignmentIsOffNearThePlanEnd) {
  TestCostmap map(20, 20, 0.1);
  DwaPlanner planner(singleSampleParams(), 0.05);
  planner.setCostmap(map.view);
  // Plan end 0.3 m from the robot: 0.09 ≤ 0.325² · 1 → alignment scale 0; path keeps 0.6·0.1.
  planner.updatePlanAndLocalCosts({0.55, 1.05, 0.0}, straightPlan(0.55, 0.85, 1.05, 0.05), squareFootprint(0.1));
  EXPECT_EQ(planner.alignmentCritic().scale(), 0.0);
  EXPECT_NEAR(planner.pathCritic().scale(), 0.06, 1e-15);
  // Farther away it is back on.
  planner.updatePlanAndLocalCosts({0.55, 1.05, 0.0}, straightPlan(0.55, 1.55, 1.05, 0.05), squareFootprint(0.1));
  EXPECT_NEAR(planner.alignmentCritic().scale(), 0.06, 1e-15);
  // cheat_factor 10 widens the zone to 0.325·sqrt(10) = 1.03 m: a plan end 1.0 m away is inside it.
  DwaParameters p = singleSampleParams();
  p.cheat_factor = 10.0;
  planner.reconfigure(p);
  planner.updatePlanAndLocalCosts({0.55, 1.05, 0.0}, straightPlan(0.55, 1.55, 1.05, 0.05), squareFootprint(0.1));
  EXPECT_EQ(planner.alignmentCritic().scale(), 0.0);
}

TEST(DwaPlanner, NoseGoalIsMovedBeyondThePlanEnd) {
  TestCostmap map(40, 40, 0.1);
  DwaPlanner planner(singleSampleParams(), 0.05);
  planner.setCostmap(map.view);
  // Robot (1.05, 1.05), plan end (2.05, 1.05): the front goal is 0.325 further along +x, at 2.375 → cell 23,
  // while the plain goal stays at cell 20.
  const Pose2D pose{1.05, 1.05, 0.0};
  planner.updatePlanAndLocalCosts(pose, straightPlan(1.05, 2.05, 1.05, 0.05), squareFootprint(0.1));
  ASSERT_TRUE(planner.findBestPath(pose, {0.5, 0, 0}).valid);
  EXPECT_DOUBLE_EQ(planner.goalFrontCritic().grid().localGoalX(), 2.35);
  EXPECT_DOUBLE_EQ(planner.goalCritic().grid().localGoalX(), 2.05);
}

TEST(DwaPlanner, NothingValidGivesMinusSevenAndZeroCommand) {
  TestCostmap map(20, 20, 0.1, 0.0, 0.0, 254);  // everything lethal
  DwaPlanner planner(DwaParameters{}, 0.05);
  planner.setCostmap(map.view);
  const Pose2D pose{1.05, 1.05, 0.0};
  planner.updatePlanAndLocalCosts(pose, straightPlan(1.05, 1.85, 1.05, 0.05), squareFootprint(0.1));
  std::vector<SampleRecord> samples;
  const BestPath best = planner.findBestPath(pose, {0.2, 0, 0}, &samples);
  EXPECT_FALSE(best.valid);
  EXPECT_EQ(best.cost, -7.0);
  EXPECT_EQ(best.cmd.vx, 0.0);
  EXPECT_TRUE(best.points.empty());
  for (const SampleRecord& s : samples) {
    EXPECT_TRUE(s.cost == -1.0 || s.cost == -6.0) << s.cost;
  }
}

TEST(DwaPlanner, OccdistZeroDisablesCollisionChecking) {
  TestCostmap map(20, 20, 0.1);
  for (unsigned int y = 0; y < 20; ++y) map.set(12, y, 254);
  DwaParameters p = singleSampleParams();
  p.occdist_scale = 0.0;
  p.path_distance_bias = 0.0;
  p.goal_distance_bias = 0.0;
  DwaPlanner planner(p, 0.05);
  planner.setCostmap(map.view);
  const Pose2D pose{1.05, 1.05, 0.0};
  planner.updatePlanAndLocalCosts(pose, straightPlan(1.05, 1.85, 1.05, 0.05), squareFootprint(0.2));
  const BestPath best = planner.findBestPath(pose, {0.5, 0, 0});
  EXPECT_TRUE(best.valid);
  EXPECT_EQ(best.cost, 0.0);
}

/// Critic with a fixed score per sample index (by xv), for the scoring framework.
class TableCritic : public TrajectoryCritic {
 public:
  explicit TableCritic(std::vector<double> scores, bool expensive = false)
      : scores_(std::move(scores)), expensive_(expensive) {}
  std::string name() const override { return "table"; }
  bool expensive() const override { return expensive_; }
  double score(const Trajectory& t) const override {
    ++calls;
    return scores_[static_cast<std::size_t>(t.xv * 10.0f + 0.5f)];
  }
  mutable int calls = 0;

 private:
  std::vector<double> scores_;
  bool expensive_;
};

TEST(ScoredSamplingPlanner, FirstLowestWinsAndLosersStopEarly) {
  DwaParameters p;
  p.min_vel_trans = 0.0;
  p.min_vel_theta = 0.0;
  p.min_vel_y = 0.0;
  p.max_vel_y = 0.0;
  p.max_vel_theta = 0.0;
  p.min_vel_x = 0.1;
  p.max_vel_x = 0.5;
  p.acc_lim_x = 20.0;
  p.vx_samples = 5;
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0.3f, 0, 0}, {1, 0, 0}, p, 0.05);
  ASSERT_EQ(gen.samples().size(), 5u);  // vx 0.1 … 0.5
  // Samples 0.1 … 0.5 score 3, 2, 2, -6, 5 on the first critic and 1 on the second (an expensive one).
  TableCritic first({0, 3, 2, 2, -6, 5});
  TableCritic second({0, 1, 1, 1, 1, 1}, true);
  ScoredSamplingPlanner scorer({&first, &second});
  Trajectory best;
  ASSERT_TRUE(scorer.findBestTrajectory(gen, best, nullptr));
  EXPECT_FLOAT_EQ(best.xv, 0.2f);  // 3 for both 0.2 and 0.3: the earlier one wins
  EXPECT_EQ(best.cost, 3.0);
  // Sample 0.4 fails on the first critic and sample 0.5 scores 5 > best 3 on it: neither reaches the second.
  EXPECT_EQ(second.calls, 3);
  std::vector<SampleRecord> all;
  second.calls = 0;
  ASSERT_TRUE(scorer.findBestTrajectory(gen, best, &all));
  ASSERT_EQ(all.size(), 5u);
  EXPECT_EQ(all[0].cost, 4.0);
  EXPECT_EQ(all[3].cost, -6.0);
  EXPECT_EQ(all[4].cost, 6.0);  // full cost without early exit
  EXPECT_EQ(scorer.outcomes().valid, 4u);
  EXPECT_EQ(scorer.outcomes().by_code[6], 1u);
}

TEST(ScoredSamplingPlanner, InvalidCodeIsThatOfTheFirstFailingCriticInOrder) {
  // The expensive critic comes first and fails with −6; the cheap one after it fails with −3. Whether or not an
  // early exit is possible (best −1 or 10), the code is −6.
  TableCritic expensive_first({0, -6, 1, 1, 1, 1}, true);
  TableCritic cheap_second({0, -3, -3, 1, 1, 1});
  ScoredSamplingPlanner scorer({&expensive_first, &cheap_second});
  Trajectory t;
  t.xv = 0.1f;
  EXPECT_EQ(scorer.scoreTrajectory(t, -1.0), -6.0);
  EXPECT_EQ(scorer.scoreTrajectory(t, 10.0), -6.0);
  t.xv = 0.2f;
  EXPECT_EQ(scorer.scoreTrajectory(t, -1.0), -3.0);
  EXPECT_EQ(scorer.scoreTrajectory(t, 10.0), -3.0);
  // Valid totals are the same either way: 1·1 + 1·1.
  t.xv = 0.3f;
  EXPECT_EQ(scorer.scoreTrajectory(t, -1.0), 2.0);
  EXPECT_EQ(scorer.scoreTrajectory(t, 10.0), 2.0);
}

TEST(ScoredSamplingPlanner, ZeroScaleCriticIsSkipped) {
  TableCritic invalidating({0, -6, -6, -6, -6, -6});
  invalidating.setScale(0.0);
  TableCritic cost({0, 1, 1, 1, 1, 1});
  ScoredSamplingPlanner scorer({&invalidating, &cost});
  Trajectory t;
  t.xv = 0.1f;
  EXPECT_EQ(scorer.scoreTrajectory(t, -1.0), 1.0);
  EXPECT_EQ(invalidating.calls, 0);
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
