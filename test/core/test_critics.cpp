#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "hybrid_local_planner/dwa/map_grid_critic.h"
#include "hybrid_local_planner/dwa/obstacle_critic.h"
#include "hybrid_local_planner/dwa/oscillation_critic.h"
#include "hybrid_local_planner/dwa/twirling_critic.h"
#include "test_support.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

using testing_support::squareFootprint;
using testing_support::TestCostmap;

Trajectory trajectoryAt(std::vector<Float3> points, float vx = 0.0f, float vy = 0.0f, float vth = 0.0f) {
  Trajectory t;
  t.points = std::move(points);
  t.xv = vx;
  t.yv = vy;
  t.thetav = vth;
  return t;
}

ObstacleCritic obstacleCritic(const CostmapView* map, const Footprint& footprint) {
  ObstacleCritic critic;
  critic.setCostmap(map);
  critic.setFootprint(footprint);
  critic.setScalingParams(0.55, 0.2, 0.25);
  return critic;
}

TEST(ObstacleCritic, FootprintScalesWithSpeed) {
  TestCostmap map(10, 10, 0.1);
  ObstacleCritic critic = obstacleCritic(&map.view, squareFootprint(0.1));
  // 1 + 0.2·(v − 0.25)/(0.55 − 0.25): v = 0.55 → 1.2, v = 0.4 → 1.1, v ≤ 0.25 → 1.
  EXPECT_NEAR(critic.scalingFactor(trajectoryAt({}, 0.55f)), 1.2, 1e-6);
  EXPECT_NEAR(critic.scalingFactor(trajectoryAt({}, 0.4f)), 1.1, 1e-6);
  EXPECT_NEAR(critic.scalingFactor(trajectoryAt({}, 0.0f, 0.4f)), 1.1, 1e-6);
  EXPECT_EQ(critic.scalingFactor(trajectoryAt({}, 0.25f)), 1.0);
  EXPECT_EQ(critic.scalingFactor(trajectoryAt({}, 0.1f)), 1.0);
}

TEST(ObstacleCritic, ScaledFootprintReachesAnObstacle) {
  // 0.1 m cells, robot centre at (1.05, 1.05) = cell 10, a lethal wall in column 13 (x from 1.3 to 1.4).
  TestCostmap map(20, 20, 0.1);
  for (unsigned int y = 0; y < 20; ++y) map.set(13, y, 254);
  ObstacleCritic critic = obstacleCritic(&map.view, squareFootprint(0.2));
  // Half side 0.2: right edge at 1.25 (scale 1) or 1.05 + 0.24 = 1.29 (scale 1.2), both in cell 12: clear.
  EXPECT_GE(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}}, 0.55f)), 0.0);
  // Half side 0.22: scale 1 → 1.27 (cell 12) clear; scale 1.2 → 1.05 + 0.264 = 1.314 (cell 13) hits.
  critic.setFootprint(squareFootprint(0.22));
  EXPECT_GE(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}}, 0.2f)), 0.0);
  EXPECT_EQ(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}}, 0.55f)), ObstacleCritic::kCollision);
}

TEST(ObstacleCritic, InteriorIsNotCheckedButCentreCostCounts) {
  TestCostmap map(20, 20, 0.1);
  ObstacleCritic critic = obstacleCritic(&map.view, squareFootprint(0.3));
  // Lethal cell strictly inside the polygon (centre cell 10, outline at cells 7 and 13), off the centre.
  map.set(11, 11, 254);
  EXPECT_EQ(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}})), 0.0);
  // The centre cell's own cost is taken: 120 at the centre, 50 on the outline → 120.
  map.set(10, 10, 120);
  map.set(7, 9, 50);
  EXPECT_EQ(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}})), 120.0);
  // An outline cell above the centre cost decides: 200 on the outline.
  map.set(13, 12, 200);
  EXPECT_EQ(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}})), 200.0);
  // Inscribed (253) on the outline is allowed and costs 253; lethal (254) or unknown (255) there is a collision.
  map.set(10, 13, 253);
  EXPECT_EQ(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}})), 253.0);
  map.set(10, 13, 255);
  EXPECT_EQ(critic.score(trajectoryAt({{1.05f, 1.05f, 0.0f}})), ObstacleCritic::kCollision);
}

TEST(ObstacleCritic, OffMapAndEmptyFootprint) {
  TestCostmap map(20, 20, 0.1);
  ObstacleCritic critic = obstacleCritic(&map.view, squareFootprint(0.2));
  // A vertex off the map: centre at 0.1 with half side 0.2 → x = −0.1.
  EXPECT_EQ(critic.score(trajectoryAt({{0.1f, 1.0f, 0.0f}})), ObstacleCritic::kCollision);
  // The centre off the map also gives −6 (the −7 code is never a sample's).
  EXPECT_EQ(critic.score(trajectoryAt({{-1.0f, 1.0f, 0.0f}})), ObstacleCritic::kCollision);
  critic.setFootprint({});
  EXPECT_EQ(critic.score(trajectoryAt({{1.0f, 1.0f, 0.0f}})), ObstacleCritic::kEmptyFootprint);
  EXPECT_EQ(critic.score(trajectoryAt({})), ObstacleCritic::kEmptyFootprint);
}

TEST(ObstacleCritic, MaxOrSumOverPoints) {
  TestCostmap map(20, 20, 0.1);
  map.set(5, 10, 30);
  map.set(6, 10, 40);
  ObstacleCritic critic = obstacleCritic(&map.view, {{0.0, 0.0}});  // fewer than 3 points: centre only
  const Trajectory t = trajectoryAt({{0.55f, 1.05f, 0.0f}, {0.65f, 1.05f, 0.0f}});
  EXPECT_EQ(critic.score(t), 40.0);
  critic.setSumScores(true);
  EXPECT_EQ(critic.score(t), 70.0);
  // With a point-like footprint, an inscribed centre is already a collision.
  map.set(6, 10, 253);
  EXPECT_EQ(critic.score(t), ObstacleCritic::kCollision);
}

TEST(ObstacleCritic, BoundedScoringStopsOnceTheTrajectoryLoses) {
  TestCostmap map(20, 20, 0.1);
  map.set(5, 10, 50);
  map.set(6, 10, 120);
  map.set(7, 10, 254);
  ObstacleCritic critic = obstacleCritic(&map.view, {{0.0, 0.0}});
  const Trajectory t = trajectoryAt({{0.55f, 1.05f, 0.0f}, {0.65f, 1.05f, 0.0f}, {0.75f, 1.05f, 0.0f}});
  struct AtLeast100 : ScoreBound {
    bool exceeded(double partial) const override { return partial >= 100.0; }
  };
  // Full scoring reaches the lethal third point; bounded scoring stops at 120 on the second.
  EXPECT_EQ(critic.score(t), ObstacleCritic::kCollision);
  EXPECT_EQ(critic.scoreBounded(t, AtLeast100{}), 120.0);
}

TEST(MapGridCritic, ScoresLastPointAndRejectsByCode) {
  TestCostmap map(10, 10, 1.0);
  map.set(5, 0, 254);
  auto grid = std::make_shared<MapGrid>();
  MapGridCritic path("path", MapGridMode::kPath, true, grid, true);
  path.setCostmap(&map.view);
  path.setScale(1.0);
  path.setTargetPoses({{0.5, 0.5, 0}});
  ASSERT_TRUE(path.prepare());
  // Last point at cell (3, 2): distance 3 + 2 = 5; earlier points do not count.
  EXPECT_EQ(path.score(trajectoryAt({{0.5f, 0.5f, 0.0f}, {3.5f, 2.5f, 0.0f}})), 5.0);
  // A point on the obstacle cell (5, 0), reached and marked, rejects with −3.
  EXPECT_EQ(path.score(trajectoryAt({{5.5f, 0.5f, 0.0f}, {3.5f, 2.5f, 0.0f}})), MapGridCritic::kOnObstacle);
  // Off the map: −4.
  EXPECT_EQ(path.score(trajectoryAt({{3.5f, 2.5f, 0.0f}, {10.5f, 2.5f, 0.0f}})), MapGridCritic::kOffMap);
  // Without stop_on_failure the obstacle value passes through as a cost (W·H = 100).
  MapGridCritic loose("alignment", MapGridMode::kPath, false, grid, false);
  loose.setCostmap(&map.view);
  loose.setScale(1.0);
  EXPECT_EQ(loose.score(trajectoryAt({{5.5f, 0.5f, 0.0f}})), 100.0);
}

TEST(MapGridCritic, UnreachableCellRejectsWithStopOnFailure) {
  TestCostmap map(10, 10, 1.0);
  for (unsigned int y = 0; y < 10; ++y) map.set(5, y, 254);
  auto grid = std::make_shared<MapGrid>();
  MapGridCritic goal("goal", MapGridMode::kLocalGoal, true, grid, true);
  goal.setCostmap(&map.view);
  goal.setScale(1.0);
  goal.setTargetPoses({{0.5, 0.5, 0}, {1.5, 0.5, 0}});
  ASSERT_TRUE(goal.prepare());
  EXPECT_EQ(goal.score(trajectoryAt({{7.5f, 0.5f, 0.0f}})), MapGridCritic::kUnreachable);
  EXPECT_EQ(goal.score(trajectoryAt({{1.5f, 3.5f, 0.0f}})), 3.0);
}

TEST(MapGridCritic, ForwardShiftMovesTheScoredPoint) {
  TestCostmap map(10, 10, 1.0);
  auto grid = std::make_shared<MapGrid>();
  MapGridCritic front("goal_front", MapGridMode::kLocalGoal, false, grid, true);
  front.setCostmap(&map.view);
  front.setScale(1.0);
  front.setXShift(2.0);
  front.setTargetPoses({{8.5, 0.5, 0}});
  ASSERT_TRUE(front.prepare());
  // Point (1.5, 0.5) heading 0 → nose (3.5, 0.5): distance to (8, 0) is 5. Heading π/2 → nose (1.5, 2.5): 7 + 2 = 9.
  EXPECT_EQ(front.score(trajectoryAt({{1.5f, 0.5f, 0.0f}})), 5.0);
  EXPECT_EQ(front.score(trajectoryAt({{1.5f, 0.5f, static_cast<float>(M_PI / 2)}})), 9.0);
  // Heading π: nose at x = −0.5, off the map.
  EXPECT_EQ(front.score(trajectoryAt({{1.5f, 0.5f, static_cast<float>(M_PI)}})), MapGridCritic::kOffMap);
}

TEST(TwirlingCritic, ScoresAbsoluteAngularVelocity) {
  TwirlingCritic critic;
  EXPECT_FLOAT_EQ(static_cast<float>(critic.score(trajectoryAt({}, 0.3f, 0.0f, -0.7f))), 0.7f);
  EXPECT_EQ(critic.score(trajectoryAt({}, 0.3f, 0.0f, 0.0f)), 0.0);
}

Trajectory winner(float vx, float vy, float vth) {
  Trajectory t = trajectoryAt({}, vx, vy, vth);
  t.cost = 1.0;
  return t;
}

TEST(OscillationCritic, ReversingSetsForwardFlags) {
  OscillationCritic critic;
  critic.setResetDistances(0.05, 0.2);
  critic.update({0, 0, 0}, winner(0.3f, 0, 0), 0.1);
  EXPECT_FALSE(critic.flags().any());
  critic.update({0, 0, 0}, winner(-0.2f, 0, 0), 0.1);
  // Went forward, now backward: only backward (vx ≤ 0) is allowed.
  EXPECT_TRUE(critic.flags().forward_neg_only);
  EXPECT_EQ(critic.score(trajectoryAt({}, 0.1f)), OscillationCritic::kForbidden);
  EXPECT_EQ(critic.score(trajectoryAt({}, -0.1f)), 0.0);
  EXPECT_EQ(critic.score(trajectoryAt({}, 0.0f)), 0.0);
}

TEST(OscillationCritic, FlagsResetAfterMovingFarEnough) {
  OscillationCritic critic;
  critic.setResetDistances(0.05, 0.2);
  critic.update({1, 1, 0}, winner(0.3f, 0, 0), 0.1);
  critic.update({1, 1, 0}, winner(-0.2f, 0, 0), 0.1);
  ASSERT_TRUE(critic.flags().forward_neg_only);
  critic.update({1.04f, 1, 0}, winner(-0.2f, 0, 0), 0.1);  // 0.04 m: not yet
  EXPECT_TRUE(critic.flags().forward_neg_only);
  critic.update({1.06f, 1, 0}, winner(-0.2f, 0, 0), 0.1);  // 0.06 m > 0.05
  EXPECT_FALSE(critic.flags().any());
  // Rotation beyond the reset angle also clears.
  critic.update({1, 1, 0}, winner(0.3f, 0, 0), 0.1);
  critic.update({1, 1, 0}, winner(-0.2f, 0, 0), 0.1);
  ASSERT_TRUE(critic.flags().forward_neg_only);
  critic.update({1, 1, 0.25f}, winner(-0.2f, 0, 0), 0.1);
  EXPECT_FALSE(critic.flags().any());
}

TEST(OscillationCritic, StrafeAndRotationOnlyWhenNotDriving) {
  OscillationCritic critic;
  critic.setResetDistances(0.05, 0.2);
  // Driving at 0.3 > min_vel_trans 0.1: rotation direction changes are ignored.
  critic.update({0, 0, 0}, winner(0.3f, 0, 0.5f), 0.1);
  critic.update({0, 0, 0}, winner(0.3f, 0, -0.5f), 0.1);
  EXPECT_FALSE(critic.flags().any());
  // Not driving (|vx| ≤ 0.1): left then right turn sets rot_neg_only, left then right strafe sets strafe_neg_only.
  critic.update({0, 0, 0}, winner(0.05f, 0.1f, 0.5f), 0.1);
  critic.update({0, 0, 0}, winner(0.05f, -0.1f, -0.5f), 0.1);
  EXPECT_TRUE(critic.flags().rot_neg_only);
  EXPECT_TRUE(critic.flags().strafe_neg_only);
  EXPECT_FALSE(critic.flags().rot_pos_only);
  EXPECT_EQ(critic.score(trajectoryAt({}, 0.0f, 0.0f, 0.3f)), OscillationCritic::kForbidden);
  EXPECT_EQ(critic.score(trajectoryAt({}, 0.0f, 0.1f, 0.0f)), OscillationCritic::kForbidden);
  EXPECT_EQ(critic.score(trajectoryAt({}, 0.0f, -0.1f, -0.3f)), 0.0);
}

TEST(OscillationCritic, InvalidWinnerChangesNothingAndResetClearsAll) {
  OscillationCritic critic;
  critic.update({0, 0, 0}, winner(0.3f, 0, 0), 0.1);
  Trajectory invalid = winner(-0.3f, 0, 0);
  invalid.cost = -7.0;
  critic.update({0, 0, 0}, invalid, 0.1);
  EXPECT_FALSE(critic.flags().any());
  critic.update({0, 0, 0}, winner(-0.3f, 0, 0), 0.1);
  ASSERT_TRUE(critic.flags().forward_neg_only);
  critic.reset();
  EXPECT_FALSE(critic.flags().any());
  // The remembered direction is cleared too: going forward now sets nothing.
  critic.update({0, 0, 0}, winner(0.3f, 0, 0), 0.1);
  EXPECT_FALSE(critic.flags().any());
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
