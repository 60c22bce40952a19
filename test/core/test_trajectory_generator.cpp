#include <gtest/gtest.h>

#include <cmath>

#include "hybrid_local_planner/dwa/trajectory_generator.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

DwaParameters diffDrive() {
  DwaParameters p;
  p.min_vel_y = 0.0;
  p.max_vel_y = 0.0;
  return p;
}

TEST(TrajectoryGenerator, WindowUsesSimPeriodWithDwa) {
  TrajectoryGenerator gen;
  // x: [max(0, 0.2 − 2.5·0.05), min(0.55, 0.2 + 0.125)] = [0.075, 0.325];
  // θ: [max(−1, 0.1 − 3.2·0.05), min(1, 0.1 + 0.16)] = [−0.06, 0.26].
  gen.initialise({0, 0, 0}, {0.2f, 0.0f, 0.1f}, {1, 0, 0}, diffDrive(), 0.05);
  EXPECT_NEAR(gen.windowMin()[0], 0.075, 1e-6);
  EXPECT_NEAR(gen.windowMax()[0], 0.325, 1e-6);
  EXPECT_NEAR(gen.windowMin()[2], -0.06, 1e-6);
  EXPECT_NEAR(gen.windowMax()[2], 0.26, 1e-6);
  EXPECT_EQ(gen.windowMin()[1], 0.0f);
  EXPECT_EQ(gen.windowMax()[1], 0.0f);
  // 3 x values, 1 y value, 20 θ values plus an inserted zero (the θ window straddles 0).
  EXPECT_EQ(gen.samples().size(), 3u * 1u * 21u);
}

TEST(TrajectoryGenerator, WindowIsClampedByLimits) {
  TrajectoryGenerator gen;
  // θ window: [max(−1, 0.9 − 0.16), min(1, 0.9 + 0.16)] = [0.74, 1.0].
  gen.initialise({0, 0, 0}, {0.5f, 0.0f, 0.9f}, {1, 0, 0}, diffDrive(), 0.05);
  EXPECT_NEAR(gen.windowMax()[0], 0.55, 1e-6);
  EXPECT_NEAR(gen.windowMin()[0], 0.375, 1e-6);
  EXPECT_NEAR(gen.windowMin()[2], 0.74, 1e-6);
  EXPECT_FLOAT_EQ(gen.windowMax()[2], 1.0f);
}

TEST(TrajectoryGenerator, SamplesAreXOuterThenYThenTheta) {
  DwaParameters p;
  p.vx_samples = 2;
  p.vy_samples = 2;
  p.vth_samples = 2;
  p.acc_lim_x = 2.0;
  p.acc_lim_y = 2.0;
  p.acc_lim_theta = 2.0;
  TrajectoryGenerator gen;
  // Windows from rest with sim_period 0.05: x [0, 0.1], y [−0.1, 0.1] (+0 inserted), θ [−0.1, 0.1] (+0).
  gen.initialise({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, p, 0.05);
  const auto& s = gen.samples();
  ASSERT_EQ(s.size(), 2u * 3u * 3u);
  EXPECT_FLOAT_EQ(s[0][0], 0.0f);
  EXPECT_FLOAT_EQ(s[0][1], -0.1f);
  EXPECT_FLOAT_EQ(s[0][2], -0.1f);
  EXPECT_FLOAT_EQ(s[1][2], 0.0f);
  EXPECT_FLOAT_EQ(s[2][2], 0.1f);
  EXPECT_FLOAT_EQ(s[3][1], 0.0f);
  EXPECT_FLOAT_EQ(s[9][0], 0.1f);
}

TEST(TrajectoryGenerator, RolloutModeCapsSpeedByGoalDistance) {
  DwaParameters p = diffDrive();
  p.use_dwa = false;
  TrajectoryGenerator gen;
  // Goal 0.51 m away: max_vel_x' = max(min(0.55, 0.51/1.7 = 0.3), 0) = 0.3; window over sim_time 1.7:
  // x [max(0, 0.1 − 4.25), min(0.3, 0.1 + 4.25)] = [0, 0.3].
  gen.initialise({0, 0, 0}, {0.1f, 0.0f, 0.0f}, {0.51f, 0.0f, 0.0f}, p, 0.05);
  EXPECT_NEAR(gen.windowMax()[0], 0.3, 1e-6);
  EXPECT_EQ(gen.windowMin()[0], 0.0f);
  EXPECT_FLOAT_EQ(gen.windowMax()[2], 1.0f);
  EXPECT_FLOAT_EQ(gen.windowMin()[2], -1.0f);
}

TEST(TrajectoryGenerator, RejectsOnlyWhenSlowInBothSenses) {
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, DwaParameters{}, 0.05);
  Trajectory t;
  EXPECT_FALSE(gen.generate({0.0f, 0.0f, 0.0f}, t));   // zero
  EXPECT_FALSE(gen.generate({0.05f, 0.0f, 0.2f}, t));  // 0.05 < 0.1 and 0.2 < 0.4
  EXPECT_TRUE(gen.generate({0.05f, 0.0f, 0.5f}, t));   // turning fast enough
  EXPECT_TRUE(gen.generate({0.0f, 0.0f, 0.4f}, t));    // pure rotation at min_vel_theta
  EXPECT_TRUE(gen.generate({0.1f, 0.0f, 0.0f}, t));    // straight at min_vel_trans
  EXPECT_TRUE(gen.generate({0.09995f, 0.0f, 0.0f}, t));  // within eps 1e-4 of min_vel_trans
}

TEST(TrajectoryGenerator, RejectsFasterThanMaxVelTrans) {
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, DwaParameters{}, 0.05);
  Trajectory t;
  EXPECT_FALSE(gen.generate({0.5f, 0.3f, 0.0f}, t));  // hypot 0.583 > 0.55
  EXPECT_TRUE(gen.generate({0.5f, 0.2f, 0.0f}, t));   // hypot 0.539
  EXPECT_TRUE(gen.generate({0.55005f, 0.0f, 0.0f}, t));  // within eps
}

TEST(TrajectoryGenerator, StepCountFromDistanceOrAngle) {
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, DwaParameters{}, 0.05);
  // 0.55·1.7/0.025 = 37.4 → 38; 1.0·1.7/0.1 = 17.
  EXPECT_EQ(gen.stepCount({0.55f, 0.0f, 1.0f}), 38);
  EXPECT_EQ(gen.stepCount({0.0f, 0.0f, 1.0f}), 17);
  EXPECT_EQ(gen.stepCount({0.0f, 0.0f, 0.0f}), 0);
}

TEST(TrajectoryGenerator, StepCountSeesSinglePrecision) {
  DwaParameters p;
  p.sim_time = 1.0;
  p.sim_granularity = 0.025;
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, p, 0.05);
  // float(−0.1) = −0.100000001490116: 4.0000000596 steps → 5 (the double −0.1 would give exactly 4).
  EXPECT_EQ(gen.stepCount({0.0f, -0.1f, 0.0f}), 5);
  EXPECT_EQ(static_cast<int>(std::ceil(0.1 * 1.0 / 0.025)), 4);
}

TEST(TrajectoryGenerator, PointsStartAtPoseAndOmitTheEnd) {
  DwaParameters p;
  p.sim_time = 1.0;
  p.sim_granularity = 0.1;
  TrajectoryGenerator gen;
  gen.initialise({1.0f, 2.0f, 0.0f}, {0.5f, 0, 0}, {3, 2, 0}, p, 0.05);
  Trajectory t;
  ASSERT_TRUE(gen.generate({0.5f, 0.0f, 0.0f}, t));
  // 0.5·1/0.1 = 5 steps of dt 0.2: x = 1.0, 1.1, 1.2, 1.3, 1.4 (the pose at t = 1, x = 1.5, is not stored).
  ASSERT_EQ(t.points.size(), 5u);
  EXPECT_DOUBLE_EQ(t.time_delta, 0.2);
  EXPECT_FLOAT_EQ(t.points[0][0], 1.0f);
  EXPECT_FLOAT_EQ(t.points[0][1], 2.0f);
  EXPECT_NEAR(t.points[4][0], 1.4, 1e-6);
  EXPECT_NEAR(t.points[4][1], 2.0, 1e-6);
  EXPECT_FLOAT_EQ(t.xv, 0.5f);
  EXPECT_EQ(t.cost, -1.0);
}

TEST(TrajectoryGenerator, EulerUsesHeadingAtStepStart) {
  DwaParameters p;
  p.sim_time = 1.0;
  p.sim_granularity = 0.1;
  p.angular_sim_granularity = 0.25;
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0, 0, 0}, {1, 0, 0}, p, 0.05);
  Trajectory t;
  // Sample (0.2, 0, 1.0): distance steps 2, angle steps 4 → 4 steps, dt 0.25.
  ASSERT_TRUE(gen.generate({0.2f, 0.0f, 1.0f}, t));
  ASSERT_EQ(t.points.size(), 4u);
  // Step 1 from heading 0: x = 0.05, y = 0, θ = 0.25. Step 2 from heading 0.25: x += 0.05·cos 0.25, y += 0.05·sin 0.25.
  EXPECT_NEAR(t.points[1][0], 0.05, 1e-7);
  EXPECT_NEAR(t.points[1][1], 0.0, 1e-7);
  EXPECT_NEAR(t.points[1][2], 0.25, 1e-7);
  EXPECT_NEAR(t.points[2][0], 0.05 + 0.05 * std::cos(0.25), 1e-7);
  EXPECT_NEAR(t.points[2][1], 0.05 * std::sin(0.25), 1e-7);
  EXPECT_NEAR(t.points[2][2], 0.5, 1e-7);
}

TEST(TrajectoryGenerator, RolloutRecordsFirstAcceleratedVelocity) {
  DwaParameters p = diffDrive();
  p.use_dwa = false;
  p.sim_time = 1.0;
  p.sim_granularity = 0.1;
  p.acc_lim_x = 1.0;
  TrajectoryGenerator gen;
  gen.initialise({0, 0, 0}, {0.1f, 0, 0}, {5, 0, 0}, p, 0.05);
  Trajectory t;
  // Target 0.5 from 0.1: 5 steps, dt 0.2, acc 1 → the recorded velocity is min(0.5, 0.1 + 0.2) = 0.3; the loop
  // accelerates once more before the first integration (0.3 → 0.5), so the second point is x = 0.5·0.2 = 0.1.
  ASSERT_TRUE(gen.generate({0.5f, 0.0f, 0.0f}, t));
  EXPECT_NEAR(t.xv, 0.3, 1e-6);
  ASSERT_EQ(t.points.size(), 5u);
  EXPECT_NEAR(t.points[1][0], 0.5 * 0.2, 1e-6);
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
