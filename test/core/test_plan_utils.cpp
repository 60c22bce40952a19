#include <gtest/gtest.h>

#include <cmath>

#include "hybrid_local_planner/geometry/angles.h"
#include "hybrid_local_planner/geometry/plan_utils.h"
#include "test_support.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

using namespace ::hybrid_local_planner::geometry;  // NOLINT: the helpers under test

using testing_support::TestCostmap;

Plan planAlongX(std::vector<double> xs) {
  Plan plan;
  for (double x : xs) plan.push_back({x, 0.0, 0.0});
  return plan;
}

TEST(PlanCropping, KeepsFirstInRadiusRunPlusOnePoseBeyond) {
  // Robot at 0, radius 2: skip −3; keep −1, 0, 1, 2 (2 is on the circle) and 3 (the first beyond); stop before 4
  // and never come back for the later 1.
  const Plan cropped = cropPlanToWindow(planAlongX({-3, -1, 0, 1, 2, 3, 4, 1}), {0, 0, 0}, 2.0);
  ASSERT_EQ(cropped.size(), 5u);
  EXPECT_EQ(cropped.front().x, -1.0);
  EXPECT_EQ(cropped.back().x, 3.0);
}

TEST(PlanCropping, EmptyWhenNothingIsWithinRadius) {
  EXPECT_TRUE(cropPlanToWindow(planAlongX({5, 6, 7}), {0, 0, 0}, 2.0).empty());
  EXPECT_TRUE(cropPlanToWindow({}, {0, 0, 0}, 2.0).empty());
}

TEST(PlanCropping, SinglePoseBeyondAfterRun) {
  // Only the last pose is within the radius: it alone is kept.
  const Plan cropped = cropPlanToWindow(planAlongX({9, 8, 1.5}), {0, 0, 0}, 2.0);
  ASSERT_EQ(cropped.size(), 1u);
  EXPECT_EQ(cropped[0].x, 1.5);
}

TEST(PlanCropping, WindowRadiusIsHalfTheLargerSide) {
  TestCostmap map(80, 120, 0.05);
  EXPECT_DOUBLE_EQ(localWindowRadius(map.view), 3.0);
}

TEST(PlanPruning, ErasesFrontPosesOneMetreOrFarther) {
  Plan local = planAlongX({1.5, 1.0, 0.5, 1.2});
  Plan global = planAlongX({9, 8, 7, 6, 5});
  // 1.5 and exactly 1.0 are erased (≥ 1 m); 0.5 stops the pruning, so the later 1.2 stays.
  EXPECT_EQ(prunePlan({0, 0, 0}, local, global), 2u);
  ASSERT_EQ(local.size(), 2u);
  EXPECT_EQ(local[0].x, 0.5);
  ASSERT_EQ(global.size(), 3u);
  EXPECT_EQ(global[0].x, 7.0);
}

TEST(PlanPruning, CanEraseEverything) {
  Plan local = planAlongX({3, 4});
  Plan global = planAlongX({3, 4});
  EXPECT_EQ(prunePlan({0, 0, 0}, local, global), 2u);
  EXPECT_TRUE(local.empty());
  EXPECT_TRUE(global.empty());
}

TEST(Angles, ShortestAngularDistanceWraps) {
  EXPECT_NEAR(shortestAngularDistance(3.0, -3.0), 2 * M_PI - 6.0, 1e-12);
  EXPECT_NEAR(shortestAngularDistance(-3.0, 3.0), 6.0 - 2 * M_PI, 1e-12);
  EXPECT_NEAR(shortestAngularDistance(0.5, 0.2), -0.3, 1e-12);
  EXPECT_NEAR(normalizeAngle(3 * M_PI), M_PI, 1e-12);
}

TEST(Angles, YawThroughQuaternionRoundTripsAndWraps) {
  EXPECT_NEAR(yawThroughQuaternion(0.7), 0.7, 1e-15);
  EXPECT_NEAR(yawThroughQuaternion(-2.5), -2.5, 1e-15);
  EXPECT_NEAR(yawThroughQuaternion(4.0), 4.0 - 2 * M_PI, 1e-12);
}

TEST(PlanUtils, PositionDistance) { EXPECT_DOUBLE_EQ(positionDistance({1, 1, 0}, {4, 5, 0}), 5.0); }

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
