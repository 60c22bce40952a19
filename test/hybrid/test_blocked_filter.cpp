#include <gtest/gtest.h>

#include <vector>

#include "hybrid_local_planner/hybrid/blocked_filter.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

/// The filter's output after each verdict of `verdicts` (1 = blocked).
std::vector<int> run(BlockedFilter& filter, const std::vector<int>& verdicts) {
  std::vector<int> out;
  for (int v : verdicts) {
    out.push_back(filter.push(v != 0).blocked ? 1 : 0);
  }
  return out;
}

TEST(BlockedFilter, SeedSettingNeedsThreeBlockedInARow) {
  BlockedFilter filter;  // n = 3, tau = 1
  EXPECT_EQ(run(filter, {1, 1, 1, 0, 1, 1, 1, 1}), (std::vector<int>{0, 0, 1, 0, 0, 0, 1, 1}));
  EXPECT_DOUBLE_EQ(filter.state().blocked_fraction, 1.0);
  EXPECT_EQ(filter.state().history.size(), 3u);
}

TEST(BlockedFilter, TwoOfThree) {
  BlockedFilter filter(3, 2.0 / 3.0);
  EXPECT_EQ(run(filter, {1, 0, 1, 0, 0, 1, 1}), (std::vector<int>{0, 0, 1, 0, 0, 0, 1}));
  // The same with tau written as a decimal below 2/3.
  BlockedFilter rounded(3, 0.666);
  EXPECT_EQ(run(rounded, {1, 1, 0}), (std::vector<int>{0, 1, 1}));
}

TEST(BlockedFilter, FiveWithTauPointSix) {
  BlockedFilter filter(5, 0.6);
  // Fractions 1/5, 2/5, 3/5, 3/5, 3/5, 2/5 (the first verdict has left the window), 2/5, 2/5, 3/5.
  EXPECT_EQ(run(filter, {1, 1, 1, 0, 0, 0, 1, 1, 1}), (std::vector<int>{0, 0, 1, 1, 1, 0, 0, 0, 1}));
  EXPECT_NEAR(filter.state().blocked_fraction, 0.6, 1e-12);
}

TEST(BlockedFilter, WindowOfOneFollowsEachVerdict) {
  BlockedFilter filter(1, 1.0);
  EXPECT_EQ(run(filter, {1, 0, 1, 1, 0}), (std::vector<int>{1, 0, 1, 1, 0}));
}

TEST(BlockedFilter, LowThresholdSwitchesOnTheFirstBlockedVerdict) {
  BlockedFilter filter(3, 0.3);
  EXPECT_EQ(run(filter, {0, 1, 0, 0, 0}), (std::vector<int>{0, 1, 1, 1, 0}));
}

TEST(BlockedFilter, ResetStartsOver) {
  BlockedFilter filter;
  run(filter, {1, 1, 1});
  ASSERT_TRUE(filter.blocked());
  filter.reset();
  EXPECT_FALSE(filter.blocked());
  EXPECT_TRUE(filter.state().history.empty());
  EXPECT_EQ(run(filter, {1, 1, 1}), (std::vector<int>{0, 0, 1}));
}

TEST(BlockedFilter, ConfigureClampsAndClears) {
  BlockedFilter filter;
  run(filter, {1, 1, 1});
  filter.configure(0, 5.0);
  EXPECT_EQ(filter.state().window, 1);
  EXPECT_DOUBLE_EQ(filter.state().threshold, 1.0);
  EXPECT_TRUE(filter.state().history.empty());
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
