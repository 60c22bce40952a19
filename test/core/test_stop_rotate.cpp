#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hybrid_local_planner/dwa/stop_rotate_controller.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

/// Records the samples checked and answers with a fixed verdict.
struct RecordingCheck {
  bool verdict = true;
  std::vector<Float3> samples;
  TrajectoryCheck fn() {
    return [this](const Float3&, const Float3&, const Float3& s) {
      samples.push_back(s);
      return verdict;
    };
  }
};

DwaParameters stopRotateParams() {
  DwaParameters p;  // acc 2.5 / 2.5 / 3.2, min/max θ 0.4 / 1.0, yaw tolerance 0.1, stopped 0.1 / 0.1
  return p;
}

const PlanPose kGoal{1.0, 1.0, 0.0};

TEST(StopRotate, ArrivedGivesZeroAndStopsRotating) {
  LatchedStopRotateController c;
  RecordingCheck check;
  const StopRotateCommand r = c.computeVelocityCommands({1, 1, 0.05}, {0.3, 0, 0.2}, kGoal, stopRotateParams(), 0.1,
                                                        check.fn());
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.action, StopRotateAction::kArrived);
  EXPECT_EQ(r.cmd.vx, 0.0);
  EXPECT_EQ(r.cmd.vth, 0.0);
  EXPECT_TRUE(check.samples.empty());
}

TEST(StopRotate, BrakesWithAccelerationLimitsWhileMoving) {
  LatchedStopRotateController c;
  RecordingCheck check;
  // vx 0.3 − 2.5·0.1 = 0.05; vy −0.2 → −(0.2 − 0.25 → 0) = 0; ω 0.5 − 3.2·0.1 = 0.18.
  const StopRotateCommand r = c.computeVelocityCommands({1, 1, 1.0}, {0.3, -0.2, 0.5}, kGoal, stopRotateParams(), 0.1,
                                                        check.fn());
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.action, StopRotateAction::kStopping);
  EXPECT_NEAR(r.cmd.vx, 0.05, 1e-7);
  EXPECT_EQ(r.cmd.vy, 0.0);
  EXPECT_NEAR(r.cmd.vth, 0.18, 1e-7);
  EXPECT_FALSE(c.rotatingToGoal());
  ASSERT_EQ(check.samples.size(), 1u);
}

TEST(StopRotate, BrakingInCollisionGivesZeroAndFalse) {
  LatchedStopRotateController c;
  RecordingCheck check;
  check.verdict = false;
  const StopRotateCommand r = c.computeVelocityCommands({1, 1, 1.0}, {0.3, 0, 0}, kGoal, stopRotateParams(), 0.1,
                                                        check.fn());
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.cmd.vx, 0.0);
}

TEST(StopRotate, RotationProfile) {
  LatchedStopRotateController c;
  RecordingCheck check;
  // Stopped, Δ = −1 (yaw 1 → goal 0): clamp(1, 0.4, 1) = 1; accel window [−0.32, 0.32] → 0.32;
  // sqrt(2·3.2·1) = 2.53 keeps 0.32; clamp to [0.4, 1] → 0.4; sign of Δ → −0.4.
  StopRotateCommand r = c.computeVelocityCommands({1, 1, 1.0}, {0, 0, 0}, kGoal, stopRotateParams(), 0.1, check.fn());
  EXPECT_TRUE(r.ok);
  EXPECT_EQ(r.action, StopRotateAction::kRotating);
  EXPECT_NEAR(r.cmd.vth, -0.4, 1e-7);
  EXPECT_TRUE(c.rotatingToGoal());
  // Once rotating it keeps rotating even though ω = 0.5 is not "stopped": window [0.18, 0.82] → 0.82;
  // sqrt(2·3.2·1) = 2.53 → 0.82 within [0.4, 1].
  r = c.computeVelocityCommands({1, 1, 1.0}, {0, 0, 0.5}, kGoal, stopRotateParams(), 0.1, check.fn());
  EXPECT_EQ(r.action, StopRotateAction::kRotating);
  EXPECT_NEAR(r.cmd.vth, -0.82, 1e-6);
  // Close to the goal the stopping speed caps it: Δ = 0.15, ω = 0.8: clamp → 0.4, window [0.48, 1.12] → 0.48,
  // sqrt(2·3.2·0.15) = 0.9798 keeps 0.48.
  r = c.computeVelocityCommands({1, 1, -0.15}, {0, 0, 0.8}, kGoal, stopRotateParams(), 0.1, check.fn());
  EXPECT_NEAR(r.cmd.vth, 0.48, 1e-6);
  // Δ = 0.12, stopped: clamp → 0.4, window [−0.32, 0.32] → 0.32, sqrt(0.768) = 0.876 → 0.32, clamp → 0.4.
  r = c.computeVelocityCommands({1, 1, -0.12}, {0, 0, 0}, kGoal, stopRotateParams(), 0.1, check.fn());
  EXPECT_NEAR(r.cmd.vth, 0.4, 1e-6);
  // Arrival resets the rotating state.
  r = c.computeVelocityCommands({1, 1, 0.0}, {0, 0, 0.4}, kGoal, stopRotateParams(), 0.1, check.fn());
  EXPECT_EQ(r.action, StopRotateAction::kArrived);
  EXPECT_FALSE(c.rotatingToGoal());
  // The rotation checks use a pure rotation sample.
  EXPECT_EQ(check.samples[0][0], 0.0f);
  EXPECT_EQ(check.samples[0][1], 0.0f);
}

TEST(StopRotate, StoppingSpeedLimitsLargeAccelerations) {
  DwaParameters p = stopRotateParams();
  p.acc_lim_theta = 0.5;
  p.min_vel_theta = 0.0;
  LatchedStopRotateController c;
  RecordingCheck check;
  // Δ = 0.2, ω = 0.9 (rotating already, set by a first call): window [0.85, 0.95] → 0.85;
  // sqrt(2·0.5·0.2) = 0.447 → 0.447.
  c.computeVelocityCommands({1, 1, -0.2}, {0, 0, 0}, kGoal, p, 0.1, check.fn());
  const StopRotateCommand r = c.computeVelocityCommands({1, 1, -0.2}, {0, 0, 0.9}, kGoal, p, 0.1, check.fn());
  EXPECT_NEAR(r.cmd.vth, std::sqrt(0.2), 1e-6);
}

TEST(GoalChecks, PositionReachedAndLatch) {
  DwaParameters p;
  p.xy_goal_tolerance = 0.2;
  LatchedStopRotateController unlatched(false);
  EXPECT_TRUE(unlatched.isPositionReached({1.1, 1.1, 0}, kGoal, p));   // 0.141 ≤ 0.2
  EXPECT_FALSE(unlatched.isPositionReached({1.3, 1.0, 0}, kGoal, p));  // 0.3 > 0.2: the latch is not consulted
  LatchedStopRotateController latched(true);
  EXPECT_FALSE(latched.isPositionReached({1.3, 1.0, 0}, kGoal, p));
  EXPECT_TRUE(latched.isPositionReached({1.1, 1.0, 0}, kGoal, p));
  EXPECT_TRUE(latched.isPositionReached({1.3, 1.0, 0}, kGoal, p));  // latched
  latched.resetLatching();
  EXPECT_FALSE(latched.isPositionReached({1.3, 1.0, 0}, kGoal, p));
}

TEST(GoalChecks, GoalReachedNeedsHeadingAndStop) {
  DwaParameters p;  // tolerances 0.1 m, 0.1 rad; stopped 0.1 m/s, 0.1 rad/s
  LatchedStopRotateController c;
  EXPECT_TRUE(c.isGoalReached({1.05, 1.0, 0.05}, {0.05, -0.05, 0.1}, kGoal, p));
  EXPECT_FALSE(c.isGoalReached({1.05, 1.0, 0.15}, {0, 0, 0}, kGoal, p));
  EXPECT_FALSE(c.isGoalReached({1.05, 1.0, 0.0}, {0.11, 0, 0}, kGoal, p));
  EXPECT_FALSE(c.isGoalReached({1.05, 1.0, 0.0}, {0, 0, -0.11}, kGoal, p));
  EXPECT_FALSE(c.isGoalReached({1.2, 1.0, 0.0}, {0, 0, 0}, kGoal, p));
  // Heading across ±π: yaw 3.1 vs goal −3.1 differ by 0.083.
  EXPECT_TRUE(c.isGoalReached({1.0, 1.0, 3.1}, {0, 0, 0}, {1.0, 1.0, -3.1}, p));
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
