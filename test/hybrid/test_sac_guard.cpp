#include <gtest/gtest.h>

#include "hybrid_test_support.h"
#include "hybrid_local_planner/hybrid/sac_guard.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

using test_support::Grid;

VelocityLimits limits() {
  VelocityLimits l;
  l.max_vel_x = 0.5;
  l.min_vel_x = 0.0;
  l.max_vel_trans = 0.5;
  l.max_vel_theta = 1.0;
  l.acc_lim_x = 2.5;
  l.acc_lim_theta = 3.2;
  return l;
}

TEST(ClampToLimits, AccelerationFromTheCurrentVelocity) {
  bool clamped = false;
  // From (0.2, 0) within 0.1 s: v <= 0.2 + 0.25, w <= 0.32.
  const Velocity2D c = clampToLimits(1.0, 2.0, {0.2, 0.0, 0.0}, limits(), 0.1, clamped);
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(c.vx, 0.45, 1e-12);
  EXPECT_NEAR(c.vth, 0.32, 1e-12);
  EXPECT_DOUBLE_EQ(c.vy, 0.0);
}

TEST(ClampToLimits, VelocityLimitsWin) {
  bool clamped = false;
  // Reversing is not allowed (min_vel_x = 0) even though the acceleration would allow -0.25.
  const Velocity2D back = clampToLimits(-0.3, -0.1, {0.0, 0.0, 0.0}, limits(), 0.1, clamped);
  EXPECT_TRUE(clamped);
  EXPECT_DOUBLE_EQ(back.vx, 0.0);
  EXPECT_DOUBLE_EQ(back.vth, -0.1);
  // Already faster than the limit: the limit, not current - acc * dt.
  const Velocity2D fast = clampToLimits(1.5, 0.0, {1.5, 0.0, 0.0}, limits(), 0.1, clamped);
  EXPECT_DOUBLE_EQ(fast.vx, 0.5);
  // An absurd answer is brought into the limits.
  const Velocity2D absurd = clampToLimits(1e9, -1e9, {0.5, 0.0, 1.0}, limits(), 0.1, clamped);
  EXPECT_DOUBLE_EQ(absurd.vx, 0.5);
  EXPECT_NEAR(absurd.vth, 1.0 - 0.32, 1e-12);
}

TEST(ClampToLimits, CommandInsideTheLimitsPassesUnchanged) {
  bool clamped = true;
  const Velocity2D c = clampToLimits(0.3, -0.2, {0.25, 0.0, -0.1}, limits(), 0.1, clamped);
  EXPECT_FALSE(clamped);
  EXPECT_DOUBLE_EQ(c.vx, 0.3);
  EXPECT_DOUBLE_EQ(c.vth, -0.2);
}

TEST(ClampToLimits, InvertedForwardRangeGivesTheSlowestSpeedBetweenTheBounds) {
  bool clamped = false;
  VelocityLimits l = limits();
  // max_vel_x below a reverse limit: never reverse faster than min_vel_x (found by the hybrid fuzz target:
  // the guard gave -max_vel_trans).
  l.min_vel_x = -0.2;
  l.max_vel_x = -3.0;
  l.max_vel_trans = 0.55;
  EXPECT_DOUBLE_EQ(clampToLimits(-1.0, 0.0, {0.0, 0.0, 0.0}, l, 0.0, clamped).vx, -0.2);
  EXPECT_DOUBLE_EQ(clampToLimits(0.4, 0.0, {0.0, 0.0, 0.0}, l, 0.0, clamped).vx, -0.2);
  // min_vel_x above max_vel_x: never faster than max_vel_x.
  l.min_vel_x = 0.3;
  l.max_vel_x = 0.1;
  EXPECT_DOUBLE_EQ(clampToLimits(0.5, 0.0, {0.0, 0.0, 0.0}, l, 0.0, clamped).vx, 0.1);
  EXPECT_TRUE(clamped);
  EXPECT_DOUBLE_EQ(clampToLimits(0.0, 0.0, {0.0, 0.0, 0.0}, l, 0.0, clamped).vx, 0.1);
}

TEST(Rollout, StraightIntoAnInscribedCell) {
  Grid grid(20, 20, 0.1);
  grid.set(7, 10, 253);
  const BlockingRule rule{253, false};
  // From x = 0.27 at 0.5 m/s in steps of 0.1 s (half a cell): x = 0.72 at the 9th step.
  EXPECT_NEAR(rolloutCollisionTime(grid.view, rule, {0.27, 1.05, 0.0}, {0.5, 0.0, 0.0}, 1.0), 0.9, 1e-9);
  EXPECT_LT(rolloutCollisionTime(grid.view, rule, {0.27, 1.05, 0.0}, {0.5, 0.0, 0.0}, 0.8), 0.0);
  // Heading away, or turning in place: nothing is entered.
  EXPECT_LT(rolloutCollisionTime(grid.view, rule, {0.27, 1.05, M_PI}, {0.5, 0.0, 0.0}, 1.0), 0.0);
  EXPECT_LT(rolloutCollisionTime(grid.view, rule, {0.27, 1.05, 0.0}, {0.0, 0.0, 1.0}, 1.0), 0.0);
}

TEST(Rollout, TheStartCellDoesNotCount) {
  Grid grid(20, 20, 0.1);
  grid.set(2, 10, 254);
  EXPECT_LT(rolloutCollisionTime(grid.view, BlockingRule{253, false}, {0.25, 1.05, 0.0}, {0.2, 0.0, 0.0}, 1.0), 0.0);
}

TEST(GuardSacCommand, ReplacesByDwaOrStop) {
  Grid grid(20, 20, 0.1);
  grid.set(7, 10, 254);
  const BlockingRule rule{253, false};
  const Pose2D pose{0.27, 1.05, 0.0};
  const Velocity2D current{0.5, 0.0, 0.0};
  const Velocity2D dwa{0.1, 0.0, 0.5};
  GuardOptions options;
  options.rollout = true;
  options.horizon = 1.0;
  options.replace_with_dwa = true;
  GuardResult r = guardSacCommand(0.5, 0.0, current, pose, grid.view, rule, limits(), 0.1, options, true, dwa);
  EXPECT_TRUE(r.rollout_checked);
  ASSERT_TRUE(r.replaced);
  EXPECT_NEAR(r.collision_time, 0.9, 1e-9);
  EXPECT_DOUBLE_EQ(r.command.vx, 0.1);
  EXPECT_DOUBLE_EQ(r.command.vth, 0.5);
  EXPECT_NE(r.reason.find("DWA's command"), std::string::npos) << r.reason;
  // DWA has no command: a stop.
  r = guardSacCommand(0.5, 0.0, current, pose, grid.view, rule, limits(), 0.1, options, false, dwa);
  EXPECT_TRUE(r.replaced);
  EXPECT_DOUBLE_EQ(r.command.vx, 0.0);
  EXPECT_DOUBLE_EQ(r.command.vth, 0.0);
  options.replace_with_dwa = false;
  r = guardSacCommand(0.5, 0.0, current, pose, grid.view, rule, limits(), 0.1, options, true, dwa);
  EXPECT_DOUBLE_EQ(r.command.vx, 0.0);
  EXPECT_NE(r.reason.find("a stop"), std::string::npos);
  // Without the rollout only the clamp applies.
  options.rollout = false;
  r = guardSacCommand(0.5, 0.0, current, pose, grid.view, rule, limits(), 0.1, options, true, dwa);
  EXPECT_FALSE(r.rollout_checked);
  EXPECT_FALSE(r.replaced);
  EXPECT_DOUBLE_EQ(r.command.vx, 0.5);
  EXPECT_TRUE(r.reason.empty());
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
