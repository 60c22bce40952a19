#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hybrid_local_planner/dwa/local_planner.h"
#include "test_support.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

using testing_support::squareFootprint;
using testing_support::straightPlan;
using testing_support::TestCostmap;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// A 4 x 4 m free map at 0.05 m with a square robot and a plan along y = 2 from x = 2 to 3.5.
class LocalPlannerTest : public ::testing::Test {
 protected:
  LocalPlannerTest() : map_(80, 80, 0.05) {
    planner_.setCostmap(map_.view);
    planner_.setFootprint(squareFootprint(0.2));
    planner_.setPlan(straightPlan(2.0, 3.5, 2.0, 0.05));
  }

  void expectFailure(const CycleResult& r, const std::string& fragment) {
    EXPECT_FALSE(r.valid);
    EXPECT_EQ(r.cmd.vx, 0.0);
    EXPECT_EQ(r.cmd.vy, 0.0);
    EXPECT_EQ(r.cmd.vth, 0.0);
    EXPECT_NE(r.message.find(fragment), std::string::npos) << r.message;
  }

  TestCostmap map_;
  DwaLocalPlanner planner_;
};

TEST_F(LocalPlannerTest, DrivesAlongAFreePlan) {
  const CycleResult r = planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0.3, 0.0, 0.0});
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.mode, ControlMode::kDwa);
  EXPECT_GT(r.cmd.vx, 0.3);
  EXPECT_FALSE(r.trajectory.empty());
  EXPECT_TRUE(r.message.empty());
}

TEST_F(LocalPlannerTest, NonFinitePoseIsRejected) {
  expectFailure(planner_.computeVelocityCommands({kNaN, 2.0, 0.0}, {0, 0, 0}), "robot pose is not finite");
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, kInf}, {0, 0, 0}), "robot pose is not finite");
}

TEST_F(LocalPlannerTest, NonFiniteVelocityIsRejected) {
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0, kNaN, 0}), "robot velocity is not finite");
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {-kInf, 0, 0}), "robot velocity is not finite");
}

TEST_F(LocalPlannerTest, RobotOutsideTheCostmapIsRejected) {
  expectFailure(planner_.computeVelocityCommands({4.0, 2.0, 0.0}, {0, 0, 0}), "outside the costmap");
  expectFailure(planner_.computeVelocityCommands({2.0, -0.1, 0.0}, {0, 0, 0}), "outside the costmap");
}

TEST_F(LocalPlannerTest, EmptyPlanIsRejected) {
  planner_.setPlan({});
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0, 0, 0}), "global plan is empty");
}

TEST_F(LocalPlannerTest, NonFinitePlanIsRejected) {
  planner_.setPlan({{2.0, 2.0, 0.0}, {kNaN, 2.0, 0.0}});
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0, 0, 0}), "global plan pose 1 is not finite");
}

TEST_F(LocalPlannerTest, EmptyFootprintIsRejected) {
  planner_.setFootprint({});
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0, 0, 0}), "footprint is empty");
}

TEST_F(LocalPlannerTest, MissingCostmapIsRejected) {
  DwaLocalPlanner fresh;
  fresh.setFootprint(squareFootprint(0.2));
  fresh.setPlan(straightPlan(2.0, 3.5, 2.0, 0.05));
  expectFailure(fresh.computeVelocityCommands({2.0, 2.0, 0.0}, {0, 0, 0}), "no costmap");
}

TEST_F(LocalPlannerTest, PlanBeyondTheWindowIsRejected) {
  planner_.setPlan(straightPlan(10.0, 12.0, 2.0, 0.05));
  expectFailure(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0, 0, 0}), "within 2 m of the robot");
}

TEST_F(LocalPlannerTest, PlanOffTheCostmapIsRejected) {
  // Robot near the corner; the plan runs just outside the map's left edge, inside the window radius.
  planner_.setPlan({{-0.5, 0.3, 0.0}, {-0.5, 1.3, 0.0}});
  expectFailure(planner_.computeVelocityCommands({0.3, 0.3, 0.0}, {0, 0, 0}), "no pose of the local plan lies on");
}

TEST_F(LocalPlannerTest, AllBlockedNamesTheCollisions) {
  for (unsigned int y = 0; y < 80; ++y)
    for (unsigned int x = 0; x < 80; ++x) map_.set(x, y, 254);
  const CycleResult r = planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0.0, 0.0, 0.0});
  expectFailure(r, "footprint in collision");
  EXPECT_EQ(r.cost, -7.0);
}

TEST_F(LocalPlannerTest, CyclesCropThePlanToTheWindow) {
  // Plan from x = 0 to 3.9 along y = 2; robot at (0.5, 2), window radius 2: the cropped plan runs from x = 0 to the
  // first pose beyond 2 m, x = 2.55.
  planner_.setPlan(straightPlan(0.0, 3.9, 2.0, 0.05));
  const CycleResult r = planner_.computeVelocityCommands({0.5, 2.0, 0.0}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(r.valid) << r.message;
  ASSERT_FALSE(r.local_plan.empty());
  EXPECT_NEAR(r.local_plan.front().x, 0.0, 1e-9);
  EXPECT_NEAR(r.local_plan.back().x, 2.55, 1e-9);
  EXPECT_EQ(planner_.globalPlan().size(), 79u);
}

TEST_F(LocalPlannerTest, PrunePlanErasesPosesBehind) {
  DwaParameters p;
  p.prune_plan = true;
  planner_.setParameters(p);
  planner_.setPlan(straightPlan(0.0, 3.5, 2.0, 0.05));
  // Robot at x = 1.6: poses x ≤ 0.6 are ≥ 1 m away and erased (0, 0.05, …, 0.6: 13 poses).
  const CycleResult r = planner_.computeVelocityCommands({1.6, 2.0, 0.0}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_NEAR(r.local_plan.front().x, 0.65, 1e-9);
  EXPECT_EQ(planner_.globalPlan().size(), 71u - 13u);
}

TEST_F(LocalPlannerTest, PruningSurvivesThePlanBeingReExpressed) {
  DwaParameters p;
  p.prune_plan = true;
  planner_.setParameters(p);
  const Plan full = straightPlan(0.0, 3.5, 2.0, 0.05);
  planner_.setPlan(full);
  ASSERT_TRUE(planner_.computeVelocityCommands({1.6, 2.0, 0.0}, {0.0, 0.0, 0.0}).valid);
  EXPECT_EQ(planner_.prunedPoseCount(), 13u);
  // The adapter hands the whole plan again each cycle, re-expressed in the costmap frame (here shifted by 1 cm
  // in y); the core drops what it pruned.
  Plan shifted = full;
  for (PlanPose& pose : shifted) {
    pose.y += 0.01;
  }
  planner_.updateGlobalPlan(shifted);
  ASSERT_EQ(planner_.globalPlan().size(), 71u - 13u);
  EXPECT_NEAR(planner_.globalPlan().front().x, 0.65, 1e-9);
  EXPECT_NEAR(planner_.globalPlan().front().y, 2.01, 1e-12);
  // Pruning goes on from there: at x = 1.82 four more poses (0.65 .. 0.8) are 1 m or more away.
  ASSERT_TRUE(planner_.computeVelocityCommands({1.82, 2.01, 0.0}, {0.0, 0.0, 0.0}).valid);
  EXPECT_EQ(planner_.prunedPoseCount(), 17u);
  planner_.updateGlobalPlan(shifted);
  EXPECT_EQ(planner_.globalPlan().size(), 71u - 17u);
  // A new plan starts the count over.
  planner_.setPlan(full);
  EXPECT_EQ(planner_.prunedPoseCount(), 0u);
  EXPECT_EQ(planner_.globalPlan().size(), 71u);
}

TEST_F(LocalPlannerTest, SetPlanResetsOscillationFlags) {
  // Forward then backward winners set forward_neg_only (driven through the planner with a reversing robot).
  DwaParameters p;
  p.min_vel_x = -0.3;
  planner_.setParameters(p);
  // Plan behind the robot: DWA reverses after a forward cycle.
  planner_.setPlan(straightPlan(2.0, 3.5, 2.0, 0.05));
  ASSERT_TRUE(planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0.3, 0.0, 0.0}).valid);
  planner_.setPlan({{1.2, 2.0, 0.0}, {1.0, 2.0, 0.0}});
  const CycleResult back = planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {-0.2, 0.0, 0.0});
  ASSERT_TRUE(back.valid) << back.message;
  ASSERT_LT(back.cmd.vx, 0.0);
  // The new plan reset the flags first, then the backward winner followed a (reset) state: no restriction yet.
  EXPECT_FALSE(planner_.planner().oscillation().flags().any());
  // A forward winner now (the plan ahead again, without a new plan) sets forward_pos_only.
  planner_.planner().updatePlanAndLocalCosts({2.0, 2.0, 0.0}, straightPlan(2.0, 3.5, 2.0, 0.05), squareFootprint(0.2));
  const BestPath forward = planner_.planner().findBestPath({2.0, 2.0, 0.0}, {0.3, 0.0, 0.0});
  ASSERT_GT(forward.cmd.vx, 0.0);
  EXPECT_TRUE(planner_.planner().oscillation().flags().forward_pos_only);
  planner_.setPlan(straightPlan(2.0, 3.5, 2.0, 0.05));
  EXPECT_FALSE(planner_.planner().oscillation().flags().any());
}

TEST_F(LocalPlannerTest, PositionReachedHandsOverToStopRotate) {
  const Plan plan = straightPlan(2.0, 2.5, 2.0, 0.05);
  planner_.setPlan(plan);
  const CycleResult r = planner_.computeVelocityCommands({plan.back().x - 0.05, 2.0, 0.8}, {0.0, 0.0, 0.0});
  EXPECT_EQ(r.mode, ControlMode::kStopRotate);
  EXPECT_EQ(r.stop_rotate_action, StopRotateAction::kRotating);
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_NEAR(r.cmd.vth, -0.4, 1e-6);  // Δ = −0.8, stopped: 3.2·0.05 = 0.16 → raised to min_vel_theta 0.4
  EXPECT_FALSE(planner_.isGoalReached({plan.back().x - 0.05, 2.0, 0.8}, {0, 0, 0}));
  EXPECT_TRUE(planner_.isGoalReached({plan.back().x - 0.05, 2.0, 0.05}, {0, 0, 0}));
}

TEST_F(LocalPlannerTest, LatchKeepsStopRotateUntilNewPlan) {
  DwaParameters p;
  p.latch_xy_goal_tolerance = true;
  planner_.setParameters(p);
  const Plan plan = straightPlan(2.0, 2.5, 2.0, 0.05);
  planner_.setPlan(plan);
  ASSERT_EQ(planner_.computeVelocityCommands({2.45, 2.0, 0.8}, {0, 0, 0}).mode, ControlMode::kStopRotate);
  // Drifted 0.3 m away: still latched.
  EXPECT_EQ(planner_.computeVelocityCommands({2.2, 2.0, 0.8}, {0, 0, 0}).mode, ControlMode::kStopRotate);
  planner_.setPlan(plan);
  EXPECT_EQ(planner_.computeVelocityCommands({2.2, 2.0, 0.8}, {0, 0, 0}).mode, ControlMode::kDwa);
}

TEST(SimPeriod, FromControllerFrequency) {
  EXPECT_DOUBLE_EQ(simPeriodFromControllerFrequency(true, 20.0), 0.05);
  EXPECT_DOUBLE_EQ(simPeriodFromControllerFrequency(true, 5.0), 0.2);
  EXPECT_DOUBLE_EQ(simPeriodFromControllerFrequency(false, 5.0), 0.05);
  EXPECT_DOUBLE_EQ(simPeriodFromControllerFrequency(true, 0.0), 0.05);
  EXPECT_DOUBLE_EQ(simPeriodFromControllerFrequency(true, -10.0), 0.05);
}

TEST_F(LocalPlannerTest, InvalidSimPeriodFallsBack) {
  EXPECT_EQ(planner_.setSimPeriod(-1.0).size(), 1u);
  EXPECT_EQ(planner_.simPeriod(), kDefaultSimPeriod);
  EXPECT_TRUE(planner_.setSimPeriod(0.2).empty());
  EXPECT_EQ(planner_.simPeriod(), 0.2);
}

TEST_F(LocalPlannerTest, OutOfRangeParametersAreClampedWithWarnings) {
  DwaParameters p;
  p.acc_lim_theta = 50.0;
  p.sim_time = -1.0;
  const std::vector<std::string> warnings = planner_.setParameters(p);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("acc_lim_theta"), std::string::npos);
  EXPECT_NE(warnings[1].find("sim_time"), std::string::npos);
  EXPECT_EQ(planner_.parameters().acc_lim_theta, 20.0);
  EXPECT_EQ(planner_.parameters().sim_time, 0.0);
  // sim_time 0 gives every sample zero steps: nothing valid, but no crash.
  const CycleResult r = planner_.computeVelocityCommands({2.0, 2.0, 0.0}, {0.0, 0.0, 0.0});
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.message.find("rejected by the generator"), std::string::npos) << r.message;
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
