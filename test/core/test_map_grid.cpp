#include <gtest/gtest.h>

#include "hybrid_local_planner/dwa/map_grid.h"
#include "hybrid_local_planner/geometry/plan_utils.h"
#include "test_support.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

using namespace ::hybrid_local_planner::geometry;  // NOLINT: the helpers under test

using testing_support::TestCostmap;

// 5 x 5 map, 1 m cells, origin 0: cell (mx, my) centre is (mx + 0.5, my + 0.5).

TEST(MapGrid, PathModeGivesManhattanDistances) {
  TestCostmap map(5, 5, 1.0);
  MapGrid grid;
  // One-pose plan at cell (1, 1).
  ASSERT_TRUE(grid.computeFromPath(map.view, {{1.5, 1.5, 0}}));
  EXPECT_EQ(grid.distance(1, 1), 0.0);
  EXPECT_EQ(grid.distance(2, 1), 1.0);
  EXPECT_EQ(grid.distance(4, 4), 6.0);
  EXPECT_EQ(grid.distance(0, 0), 2.0);
  EXPECT_EQ(grid.obstacleDistance(), 25.0);
  EXPECT_EQ(grid.unreachableDistance(), 26.0);
}

TEST(MapGrid, ObstaclesBlockAndReadObstacleValue) {
  TestCostmap map(5, 5, 1.0);
  // A wall at x = 2 for y = 0..3 (lethal, inscribed, unknown, lethal); the gap is at y = 4.
  map.set(2, 0, 254);
  map.set(2, 1, 253);
  map.set(2, 2, 255);
  map.set(2, 3, 254);
  MapGrid grid;
  ASSERT_TRUE(grid.computeFromPath(map.view, {{0.5, 0.5, 0}}));
  EXPECT_EQ(grid.distance(2, 1), 25.0);  // inscribed counts as obstacle
  EXPECT_EQ(grid.distance(2, 2), 25.0);
  // Around the wall: (0,0) → (1,4) is 5, through the gap (2,4) 6, then down to (3,0): 6 + 1 + 4 = 11.
  EXPECT_EQ(grid.distance(2, 4), 6.0);
  EXPECT_EQ(grid.distance(3, 0), 11.0);
}

TEST(MapGrid, EnclosedCellsStayUnreachable) {
  TestCostmap map(5, 5, 1.0);
  for (unsigned int i = 0; i < 5; ++i) map.set(2, i, 254);
  MapGrid grid;
  ASSERT_TRUE(grid.computeFromPath(map.view, {{0.5, 0.5, 0}}));
  EXPECT_EQ(grid.distance(2, 3), 25.0);
  EXPECT_EQ(grid.distance(4, 4), 26.0);
}

TEST(MapGrid, PathSeedsUseTheFirstRunOnKnownCellsOnly) {
  TestCostmap map(5, 5, 1.0);
  map.set(3, 0, 255);
  MapGrid grid;
  // Plan starts off the map, enters at (0,0)…(2,0), hits unknown (3,0), then continues at (4,0): only the first run
  // is seeded; lethal cells would still be accepted.
  const Plan plan{{-1.5, 0.5, 0}, {0.5, 0.5, 0}, {1.5, 0.5, 0}, {2.5, 0.5, 0}, {3.5, 0.5, 0}, {4.5, 0.5, 0}};
  ASSERT_TRUE(grid.computeFromPath(map.view, plan));
  EXPECT_EQ(grid.distance(2, 0), 0.0);
  EXPECT_EQ(grid.distance(4, 0), 4.0);  // not a seed: (2,0)→(2,1)→(3,1)→(4,1)→(4,0)
  EXPECT_EQ(grid.distance(0, 3), 3.0);
}

TEST(MapGrid, LethalCellOnPlanIsStillASeed) {
  TestCostmap map(5, 5, 1.0);
  map.set(1, 1, 254);
  MapGrid grid;
  ASSERT_TRUE(grid.computeFromPath(map.view, {{1.5, 1.5, 0}}));
  EXPECT_EQ(grid.distance(1, 1), 0.0);
  EXPECT_EQ(grid.distance(1, 2), 1.0);
}

TEST(MapGrid, PlanOffTheMapSeedsNothing) {
  TestCostmap map(5, 5, 1.0);
  MapGrid grid;
  EXPECT_FALSE(grid.computeFromPath(map.view, {{-3, -3, 0}, {-2, -3, 0}}));
  EXPECT_EQ(grid.distance(0, 0), 26.0);
  EXPECT_FALSE(grid.computeFromLocalGoal(map.view, {{7, 7, 0}}));
  EXPECT_EQ(grid.distance(4, 4), 26.0);
}

TEST(MapGrid, LocalGoalIsLastPoseOfFirstInMapRun) {
  TestCostmap map(5, 5, 1.0);
  MapGrid grid;
  // In-map run (0.5, 2.5) … (3.5, 2.5), then off the map at x = 5.5, then back in at (1.5, 4.5).
  const Plan plan{{0.5, 2.5, 0}, {1.5, 2.5, 0}, {2.5, 2.5, 0}, {3.5, 2.5, 0}, {5.5, 2.5, 0}, {1.5, 4.5, 0}};
  ASSERT_TRUE(grid.computeFromLocalGoal(map.view, plan));
  // Densification inserts (4.5, 2.5) between 3.5 and 5.5, which is still in the map: the local goal is cell (4, 2).
  EXPECT_EQ(grid.distance(4, 2), 0.0);
  EXPECT_EQ(grid.distance(0, 2), 4.0);
  EXPECT_EQ(grid.seedCount(), 1u);
  EXPECT_DOUBLE_EQ(grid.localGoalX(), 4.5);
  EXPECT_DOUBLE_EQ(grid.localGoalY(), 2.5);
}

TEST(PlanUtils, DensifyInsertsEvenlySpacedPoses) {
  // 0.5 m apart at 0.1 m resolution: ceil(5) − 1 = 4 inserted poses, taking the later pose's yaw.
  const Plan dense = densifyPlan({{0, 0, 0.0}, {0.5, 0, 1.0}}, 0.1);
  ASSERT_EQ(dense.size(), 6u);
  EXPECT_NEAR(dense[1].x, 0.1, 1e-12);
  EXPECT_NEAR(dense[4].x, 0.4, 1e-12);
  EXPECT_EQ(dense[2].yaw, 1.0);
  EXPECT_EQ(dense[0].yaw, 0.0);
  // Close poses are left alone.
  EXPECT_EQ(densifyPlan({{0, 0, 0}, {0.05, 0, 0}}, 0.1).size(), 2u);
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner

namespace hybrid_local_planner {
namespace dwa {
namespace {

using namespace ::hybrid_local_planner::geometry;  // NOLINT: the helpers under test

/// Seeds as path mode picks them, with or without skipping far-off runs of inserted poses.
std::vector<std::size_t> pathSeeds(const CostmapView& map, const Plan& plan, bool use_box) {
  std::vector<std::size_t> seeds;
  bool started = false;
  const WorldBox box = costmapBox(map, map.resolution);
  visitDensifiedPlan(
      plan, map.resolution,
      [&](double x, double y) {
        unsigned int mx = 0;
        unsigned int my = 0;
        if (map.worldToMap(x, y, mx, my) && map.getCost(mx, my) != cost_values::kNoInformation) {
          seeds.push_back(map.index(mx, my));
          started = true;
          return true;
        }
        return !started;
      },
      use_box ? &box : nullptr);
  return seeds;
}

TEST(PlanUtils, SkippingFarRunsKeepsTheSeeds) {
  testing_support::TestCostmap map(20, 20, 0.1, 1.0, 1.0);
  map.set(5, 5, 255);
  map.set(6, 5, 255);
  // Long segments that cross the map, start or end far away, pass beside it, or cross unknown cells.
  const std::vector<Plan> plans = {
      {{-20.0, 2.05, 0}, {25.0, 2.05, 0}},
      {{-20.0, 1.55, 0}, {1.5, 1.55, 0}, {40.0, -30.0, 0}},
      {{1.5, 1.5, 0}, {1.5, 2.5, 0}, {-30.0, 2.5, 0}, {2.5, 2.5, 0}},
      {{-10.0, -10.0, 0}, {13.0, 13.0, 0}},
      {{-10.0, 0.5, 0}, {13.0, 0.5, 0}, {2.0, 2.0, 0}},
      {{1.05, -30.0, 0}, {1.05, 30.0, 0}},
  };
  for (std::size_t k = 0; k < plans.size(); ++k) {
    EXPECT_EQ(pathSeeds(map.view, plans[k], true), pathSeeds(map.view, plans[k], false)) << "plan " << k;
  }
  EXPECT_FALSE(pathSeeds(map.view, plans[0], true).empty());
}

TEST(MapGrid, FarAwayPlanPoseDoesNotBlock) {
  testing_support::TestCostmap map(20, 20, 0.1);
  MapGrid grid;
  // The second pose is 1e9 m away (1e10 inserted poses without the skip); only the part on the map matters.
  ASSERT_TRUE(grid.computeFromPath(map.view, {{0.55, 0.55, 0}, {1.0e9, 0.55, 0}}));
  EXPECT_EQ(grid.distance(19, 5), 0.0);
  EXPECT_EQ(grid.distance(19, 7), 2.0);
  ASSERT_TRUE(grid.computeFromLocalGoal(map.view, {{0.55, 0.55, 0}, {1.0e9, 0.55, 0}}));
  EXPECT_EQ(grid.distance(19, 5), 0.0);
  EXPECT_EQ(grid.distance(0, 5), 19.0);
}

TEST(MapGrid, PlanPoseWhoseSquaredDistanceOverflowsDoesNotBlock) {
  testing_support::TestCostmap map(20, 20, 0.1);
  MapGrid grid;
  // 1e200 m: the squared length overflows to infinity (this cycle used to loop forever).
  ASSERT_TRUE(grid.computeFromLocalGoal(map.view, {{0.55, 0.55, 0}, {1.0e200, 0.55, 0}}));
  EXPECT_EQ(grid.distance(19, 5), 0.0);
  EXPECT_EQ(grid.distance(0, 5), 19.0);
  ASSERT_TRUE(grid.computeFromPath(map.view, {{0.55, 0.55, 0}, {1.0e200, 0.55, 0}}));
  EXPECT_EQ(grid.distance(19, 5), 0.0);
  // A segment crossing the map from -1e200 to 1e200 (doubles there are 1e184 m apart): it must return, whatever
  // cells its rounded poses hit; the clipped run once started beyond 2^53 poses, where a double counter stalls.
  static_cast<void>(grid.computeFromLocalGoal(map.view, {{-1.0e200, 0.55, 0}, {1.0e200, 0.55, 0}}));
  // The length itself is infinite: only the poses themselves are visited.
  ASSERT_TRUE(grid.computeFromLocalGoal(map.view, {{0.55, 0.55, 0}, {1.7e308, 0.55, 0}, {-1.7e308, 0.55, 0}}));
  EXPECT_EQ(grid.distance(5, 5), 0.0);
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
