#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hybrid_test_support.h"
#include "hybrid_local_planner/hybrid/moving_guard.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

using test_support::Grid;

constexpr double kRes = 0.05;

/// A free 6 x 6 m costmap with lethal cells at the given world points.
Grid gridWith(const std::vector<FootprintPoint>& points) {
  Grid grid(120, 120, kRes);
  for (const FootprintPoint& p : points) {
    grid.set(static_cast<unsigned int>(p.x / kRes), static_cast<unsigned int>(p.y / kRes),
             cost_values::kLethalObstacle);
  }
  return grid;
}

/// The robot-facing (west) arc of a 0.25 m disc, as the laser marks it.
std::vector<FootprintPoint> arc(double cx, double cy) {
  std::vector<FootprintPoint> out;
  for (int i = 0; i < 25; ++i) {
    const double a = -1.2 + 2.4 * i / 24.0;
    out.push_back({cx - 0.25 * std::cos(a), cy + 0.25 * std::sin(a)});
  }
  return out;
}

std::vector<FootprintPoint> join(std::vector<FootprintPoint> a, const std::vector<FootprintPoint>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Footprint jackal() { return {{0.254, 0.215}, {-0.254, 0.215}, {-0.254, -0.215}, {0.254, -0.215}}; }

MovingGuardOptions single() {
  MovingGuardOptions o;
  o.enabled = true;
  o.confirm = false;
  o.back_off = false;
  o.anticipation = 0.1;
  return o;
}

/// One cycle of a robot at (x, 3) driving 0.5 m/s straight on.
MovingGuardResult cycle(MovingObstacleGuard& guard, const Grid& grid, double now, const MovingGuardOptions& o,
                        double x = 1.0) {
  return guard.apply({0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, {x, 3.0, 0.0}, jackal(), grid.view, now, 0.2, 2.5, o);
}

TEST(MovingCells, APersonWalkingAtTheRobotMovesAndAWallWithNoiseDoesNot) {
  std::vector<FootprintPoint> wall_before;
  std::vector<FootprintPoint> wall_now;
  for (int k = 0; k < 40; ++k) {
    wall_before.push_back({2.5, 1.0 + 0.05 * k});
    wall_now.push_back({k % 7 == 0 ? 2.55 : 2.5, 1.0 + 0.05 * k});  // one cell of noise
  }
  const Grid before = gridWith(join(wall_before, arc(3.2, 3.0)));
  const Grid now = gridWith(join(join(wall_now, arc(3.2, 3.0)), arc(2.6, 3.0)));
  const auto points = movingCells(now.view, before.view, {1.0, 3.0, 0.0}, 0.15, 2.4);
  ASSERT_GT(points.size(), 5u);
  for (const FootprintPoint& p : points) {
    EXPECT_LT(std::fabs(p.y - 3.0), 0.3);
    EXPECT_LT(p.x, 2.7);
  }
}

TEST(MovingCells, CellsBeyondTheEarlierSensingRangeDoNotMove) {
  const Grid before = gridWith({});
  EXPECT_TRUE(movingCells(gridWith(arc(2.6, 3.0)).view, before.view, {0.2, 3.0, 0.0}, 0.15, 2.0).empty());
  EXPECT_FALSE(movingCells(gridWith(arc(1.8, 3.0)).view, before.view, {0.2, 3.0, 0.0}, 0.15, 2.0).empty());
}

TEST(MovingGuardGeometry, PolygonDistanceAndBrakingPath) {
  const std::vector<FootprintPoint> square = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  EXPECT_DOUBLE_EQ(polygonDistance(0.0, 0.0, square), 0.0);
  EXPECT_NEAR(polygonDistance(3.0, 0.0, square), 2.0, 1e-12);
  EXPECT_NEAR(polygonDistance(2.0, 2.0, square), std::sqrt(2.0), 1e-12);
  const auto path = brakingPath({0.0, 0.0, 0.0}, 0.5, 0.0, 0.2, 2.5);
  EXPECT_NEAR(path.back().first, 0.4, 1e-12);
  EXPECT_NEAR(path.back().second.x, 0.5 * 0.2 + 0.5 * 0.5 * 0.2, 1e-3);
  // A tiny deceleration limit: the path ends after 5 s instead of running for years.
  const auto slow = brakingPath({0.0, 0.0, 0.0}, 0.5, 0.0, 0.2, 1e-12);
  EXPECT_NEAR(slow.back().first, 5.0, 1e-9);
  EXPECT_LE(slow.size(), 102u);
}

TEST(MovingObstacleGuard, AJumpedCostmapChecksAtMostTheNearestThousandCells) {
  MovingGuardOptions o = single();
  o.sensing_range = 20.0;
  MovingObstacleGuard guard;
  Grid before(200, 200, kRes);
  guard.apply({0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, {1.0, 3.0, 0.0}, jackal(), before.view, 0.0, 0.2, 2.5, o);
  Grid full(200, 200, kRes);
  for (unsigned int my = 0; my < 200; my += 2) {
    for (unsigned int mx = 0; mx < 200; mx += 2) {
      full.set(mx, my, cost_values::kLethalObstacle);
    }
  }
  const MovingGuardResult r =
      guard.apply({0.5, 0.0, 0.0}, {0.5, 0.0, 0.0}, {1.0, 3.0, 0.0}, jackal(), full.view, 0.4, 0.2, 2.5, o);
  EXPECT_EQ(r.moving_cells, 1000);
  EXPECT_TRUE(r.replaced);
}

TEST(MovingObstacleGuard, StopsForAnApproachingPersonNotForAStandingOne) {
  MovingObstacleGuard guard;
  const MovingGuardOptions o = single();
  EXPECT_FALSE(cycle(guard, gridWith(arc(3.0, 3.0)), 0.0, o).checked);  // no earlier costmap yet
  const MovingGuardResult standing = cycle(guard, gridWith(arc(3.0, 3.0)), 0.2, o);
  EXPECT_TRUE(standing.checked);
  EXPECT_EQ(standing.moving_cells, 0);
  EXPECT_FALSE(standing.replaced);
  const MovingGuardResult coming = cycle(guard, gridWith(join(arc(3.0, 3.0), arc(2.3, 3.0))), 0.4, o);
  EXPECT_GT(coming.moving_cells, 0);
  EXPECT_TRUE(coming.replaced);
  EXPECT_FALSE(coming.backed_off);
  EXPECT_DOUBLE_EQ(coming.command.vx, 0.0);
  EXPECT_DOUBLE_EQ(coming.command.vth, 0.0);
  EXPECT_NE(coming.reason.find("stop"), std::string::npos);
}

TEST(MovingObstacleGuard, DrivesOnWhenTheMovingCellsAreFar) {
  MovingObstacleGuard guard;
  cycle(guard, gridWith({}), 0.0, single());
  const MovingGuardResult r = cycle(guard, gridWith(arc(2.4, 4.6)), 0.4, single());  // 1.2 m beside the path
  EXPECT_GT(r.moving_cells, 0);
  EXPECT_FALSE(r.replaced);
  EXPECT_DOUBLE_EQ(r.command.vx, 0.5);
}

TEST(MovingObstacleGuard, BacksAwayWhenEvenAStopIsWithinReachAndTheRearIsClear) {
  MovingGuardOptions o = single();
  o.back_off = true;
  o.back_speed = 0.3;
  MovingObstacleGuard guard;
  cycle(guard, gridWith({}), 0.0, o);
  const MovingGuardResult r = cycle(guard, gridWith(arc(1.9, 3.0)), 0.4, o);
  EXPECT_TRUE(r.backed_off);
  EXPECT_DOUBLE_EQ(r.command.vx, -0.3);
  // A wall right behind the robot: a stop.
  std::vector<FootprintPoint> wall;
  for (int k = 0; k < 20; ++k) {
    wall.push_back({0.72, 2.5 + 0.05 * k});
  }
  MovingObstacleGuard walled;
  cycle(walled, gridWith(wall), 0.0, o);
  const MovingGuardResult stop = cycle(walled, gridWith(join(wall, arc(1.9, 3.0))), 0.4, o);
  EXPECT_TRUE(stop.replaced);
  EXPECT_FALSE(stop.backed_off);
  EXPECT_DOUBLE_EQ(stop.command.vx, 0.0);
}

TEST(MovingObstacleGuard, ConfirmNeedsMovingCellsInTwoCyclesRunning) {
  MovingGuardOptions o = single();
  o.confirm = true;
  MovingObstacleGuard guard;
  cycle(guard, gridWith({}), 0.0, o);
  cycle(guard, gridWith({}), 0.2, o);
  EXPECT_EQ(cycle(guard, gridWith(arc(2.6, 3.0)), 0.4, o).moving_cells, 0);  // new for the first time
  const MovingGuardResult on = cycle(guard, gridWith(join(arc(2.6, 3.0), arc(2.3, 3.0))), 0.6, o);
  EXPECT_GT(on.moving_cells, 0);
  EXPECT_TRUE(on.replaced);
}

TEST(MovingObstacleGuard, AdvanceDropsCellsThatStayWhereTheyAppeared) {
  MovingGuardOptions o = single();
  o.confirm = true;
  o.advance = true;
  std::vector<FootprintPoint> wall;
  for (int k = 0; k < 20; ++k) {
    wall.push_back({2.2, 2.5 + 0.05 * k});
  }
  MovingObstacleGuard revealed;
  cycle(revealed, gridWith({}), 0.0, o);
  cycle(revealed, gridWith({}), 0.2, o);
  cycle(revealed, gridWith(wall), 0.4, o);
  const MovingGuardResult still = cycle(revealed, gridWith(wall), 0.6, o);
  EXPECT_EQ(still.moving_cells, 0);
  EXPECT_FALSE(still.replaced);
  MovingObstacleGuard walking;
  cycle(walking, gridWith({}), 0.0, o);
  cycle(walking, gridWith({}), 0.2, o);
  cycle(walking, gridWith(arc(2.6, 3.0)), 0.4, o);
  const MovingGuardResult on = cycle(walking, gridWith(join(arc(2.6, 3.0), arc(2.3, 3.0))), 0.6, o);
  EXPECT_GT(on.moving_cells, 0);
  EXPECT_TRUE(on.replaced);
}

TEST(MovingObstacleGuard, DisabledPassesTheCommandAndKeepsNothing) {
  MovingGuardOptions o = single();
  o.enabled = false;
  MovingObstacleGuard guard;
  cycle(guard, gridWith({}), 0.0, o);
  const MovingGuardResult r = cycle(guard, gridWith(arc(1.9, 3.0)), 0.4, o);
  EXPECT_FALSE(r.checked);
  EXPECT_FALSE(r.replaced);
  EXPECT_DOUBLE_EQ(r.command.vx, 0.5);
  EXPECT_EQ(guard.frames(), 0u);
}

TEST(MovingObstacleGuard, TimeGoingBackwardsStartsOver) {
  MovingObstacleGuard guard;
  cycle(guard, gridWith({}), 5.0, single());
  cycle(guard, gridWith({}), 5.2, single());
  EXPECT_EQ(guard.frames(), 2u);
  EXPECT_FALSE(cycle(guard, gridWith(arc(1.9, 3.0)), 0.0, single()).checked);
  EXPECT_EQ(guard.frames(), 1u);
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
