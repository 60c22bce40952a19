#include <gtest/gtest.h>

#include "hybrid_local_planner/dwa/velocity_samples.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

TEST(VelocityAxis, EqualBoundsGiveOneSample) {
  const std::vector<double> s = sampleVelocityAxis(0.25, 0.25, 7);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0], 0.25);
}

TEST(VelocityAxis, ZeroInsertedWhenStraddling) {
  // (-30, 30, 4): step 20 gives -30, -10, 10, 30 and a zero between -10 and 10.
  const std::vector<double> s = sampleVelocityAxis(-30, 30, 4);
  ASSERT_EQ(s.size(), 5u);
  EXPECT_DOUBLE_EQ(s[0], -30);
  EXPECT_DOUBLE_EQ(s[1], -10);
  EXPECT_DOUBLE_EQ(s[2], 0);
  EXPECT_DOUBLE_EQ(s[3], 10);
  EXPECT_DOUBLE_EQ(s[4], 30);
}

TEST(VelocityAxis, ZeroInsertedAsymmetric) {
  // (-10, 50, 4): step 20 gives -10, 10, 30, 50 with 0 between -10 and 10.
  const std::vector<double> s = sampleVelocityAxis(-10, 50, 4);
  const std::vector<double> expected{-10, 0, 10, 30, 50};
  ASSERT_EQ(s.size(), expected.size());
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_DOUBLE_EQ(s[i], expected[i]) << i;
}

TEST(VelocityAxis, NoZeroWhenZeroIsASample) {
  // (-10, 10, 3) hits 0 exactly: no extra sample.
  const std::vector<double> s = sampleVelocityAxis(-10, 10, 3);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_DOUBLE_EQ(s[1], 0.0);
}

TEST(VelocityAxis, NearZeroMiddleStillGetsZero) {
  // (-10.00001, 10, 3): middle value -0.000005, then 0 is inserted before 10.
  const std::vector<double> s = sampleVelocityAxis(-10.00001, 10, 3);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(s[1], -0.000005, 1e-12);
  EXPECT_DOUBLE_EQ(s[2], 0.0);
  EXPECT_DOUBLE_EQ(s[3], 10.0);
}

TEST(VelocityAxis, CountBelowTwoBecomesTwo) {
  const std::vector<double> s = sampleVelocityAxis(0.1, 0.3, 1);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0], 0.1);
  EXPECT_DOUBLE_EQ(s[1], 0.3);
}

TEST(VelocityAxis, InvertedWindowRunsDownwardWithoutZero) {
  // lo > hi: 0.5, 0.25, 0 ... here (0.2, -0.2, 3): 0.2, 0, -0.2 -- descending, no insertion.
  const std::vector<double> s = sampleVelocityAxis(0.3, -0.3, 4);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[0], 0.3);
  EXPECT_NEAR(s[1], 0.1, 1e-15);
  EXPECT_NEAR(s[2], -0.1, 1e-15);
  EXPECT_DOUBLE_EQ(s[3], -0.3);
}

TEST(VelocityAxis, LastSampleIsExactlyHi) {
  const std::vector<double> s = sampleVelocityAxis(0.0, 0.7, 7);
  EXPECT_EQ(s.back(), 0.7);
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
