#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

using testing_support::TestCostmap;

TEST(CostmapView, WorldToMapTruncatesAndChecksBounds) {
  TestCostmap map(10, 5, 0.1, -1.0, 2.0);
  unsigned int mx = 99;
  unsigned int my = 99;
  ASSERT_TRUE(map.view.worldToMap(-1.0, 2.0, mx, my));
  EXPECT_EQ(mx, 0u);
  EXPECT_EQ(my, 0u);
  // (−0.75 − (−1))/0.1 = 2.5 → 2; (2.49 − 2)/0.1 = 4.9 → 4.
  ASSERT_TRUE(map.view.worldToMap(-0.75, 2.49, mx, my));
  EXPECT_EQ(mx, 2u);
  EXPECT_EQ(my, 4u);
  EXPECT_FALSE(map.view.worldToMap(-1.0001, 2.1, mx, my));  // left of the origin
  EXPECT_FALSE(map.view.worldToMap(-0.5, 1.99, mx, my));    // below the origin
  EXPECT_FALSE(map.view.worldToMap(0.0, 2.1, mx, my));      // x cell 10 == size
  EXPECT_FALSE(map.view.worldToMap(-0.5, 2.5, mx, my));     // y cell 5 == size
  EXPECT_FALSE(map.view.worldToMap(std::nan(""), 2.1, mx, my));
  EXPECT_FALSE(map.view.worldToMap(INFINITY, 2.1, mx, my));
}

TEST(CostmapView, MapToWorldGivesTheCellCentre) {
  TestCostmap map(10, 5, 0.1, -1.0, 2.0);
  double wx = 0;
  double wy = 0;
  map.view.mapToWorld(3, 1, wx, wy);
  EXPECT_DOUBLE_EQ(wx, -1.0 + 3.5 * 0.1);
  EXPECT_DOUBLE_EQ(wy, 2.0 + 1.5 * 0.1);
}

TEST(CostmapView, GetCostReadsRowMajor) {
  TestCostmap map(4, 3, 1.0);
  map.set(3, 2, 77);
  EXPECT_EQ(map.view.getCost(3, 2), 77);
  EXPECT_EQ(map.cells[2 * 4 + 3], 77);
  EXPECT_EQ(map.view.getCost(2, 3 - 1), 0);
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
