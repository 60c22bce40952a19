// Tests of the compatibility costmap_2d::Costmap2D grid: conventions must match costmap_2d's.
#include <gtest/gtest.h>

#include <costmap_2d/cost_values.h>
#include <costmap_2d/costmap_2d.h>

using costmap_2d::Costmap2D;

TEST(Costmap2D, CostValuesAreCostmap2ds)
{
  EXPECT_EQ(costmap_2d::NO_INFORMATION, 255);
  EXPECT_EQ(costmap_2d::LETHAL_OBSTACLE, 254);
  EXPECT_EQ(costmap_2d::INSCRIBED_INFLATED_OBSTACLE, 253);
  EXPECT_EQ(costmap_2d::FREE_SPACE, 0);
}

TEST(Costmap2D, GeometryAccessors)
{
  Costmap2D grid(40, 20, 0.05, -1.0, 2.0, 7);
  EXPECT_EQ(grid.getSizeInCellsX(), 40u);
  EXPECT_EQ(grid.getSizeInCellsY(), 20u);
  EXPECT_DOUBLE_EQ(grid.getResolution(), 0.05);
  EXPECT_DOUBLE_EQ(grid.getOriginX(), -1.0);
  EXPECT_DOUBLE_EQ(grid.getOriginY(), 2.0);
  // costmap_2d reports (size - 1 + 0.5) * resolution.
  EXPECT_DOUBLE_EQ(grid.getSizeInMetersX(), 39.5 * 0.05);
  EXPECT_DOUBLE_EQ(grid.getSizeInMetersY(), 19.5 * 0.05);
  EXPECT_EQ(grid.getCost(39, 19), 7);
  EXPECT_EQ(grid.getDefaultValue(), 7);
}

TEST(Costmap2D, IndexIsRowMajorInY)
{
  Costmap2D grid(5, 3, 1.0, 0.0, 0.0);
  EXPECT_EQ(grid.getIndex(0, 0), 0u);
  EXPECT_EQ(grid.getIndex(4, 0), 4u);
  EXPECT_EQ(grid.getIndex(0, 1), 5u);
  EXPECT_EQ(grid.getIndex(3, 2), 13u);
  unsigned int mx = 0, my = 0;
  grid.indexToCells(13, mx, my);
  EXPECT_EQ(mx, 3u);
  EXPECT_EQ(my, 2u);
  grid.setCost(3, 2, 99);
  EXPECT_EQ(grid.getCharMap()[13], 99);
  EXPECT_EQ(grid.getCost(13u), 99);
}

TEST(Costmap2D, MapToWorldGivesTheCellCentre)
{
  Costmap2D grid(10, 10, 0.1, 1.0, -2.0);
  double wx = 0, wy = 0;
  grid.mapToWorld(0, 0, wx, wy);
  EXPECT_NEAR(wx, 1.05, 1e-12);
  EXPECT_NEAR(wy, -1.95, 1e-12);
  grid.mapToWorld(9, 3, wx, wy);
  EXPECT_NEAR(wx, 1.95, 1e-12);
  EXPECT_NEAR(wy, -1.65, 1e-12);
}

TEST(Costmap2D, WorldToMapTruncatesAndChecksBounds)
{
  Costmap2D grid(10, 10, 0.1, 1.0, -2.0);
  unsigned int mx = 0, my = 0;
  ASSERT_TRUE(grid.worldToMap(1.0, -2.0, mx, my));  // the corner belongs to cell (0, 0)
  EXPECT_EQ(mx, 0u);
  EXPECT_EQ(my, 0u);
  ASSERT_TRUE(grid.worldToMap(1.199, -1.801, mx, my));
  EXPECT_EQ(mx, 1u);
  EXPECT_EQ(my, 1u);
  ASSERT_TRUE(grid.worldToMap(1.9999, -1.0001, mx, my));
  EXPECT_EQ(mx, 9u);
  EXPECT_EQ(my, 9u);
  EXPECT_FALSE(grid.worldToMap(0.9999, -1.5, mx, my));  // left of the origin
  EXPECT_FALSE(grid.worldToMap(1.5, -2.0001, mx, my));  // below the origin
  EXPECT_FALSE(grid.worldToMap(2.0, -1.5, mx, my));     // one past the last column
  EXPECT_FALSE(grid.worldToMap(1.5, -1.0, mx, my));     // one past the last row
}

TEST(Costmap2D, WorldToMapVariants)
{
  Costmap2D grid(10, 10, 0.1, 0.0, 0.0);
  int mx = 0, my = 0;
  grid.worldToMapNoBounds(-0.25, 1.55, mx, my);
  EXPECT_EQ(mx, -2);  // truncation towards zero, as (int) does
  EXPECT_EQ(my, 15);
  grid.worldToMapEnforceBounds(-0.25, 1.55, mx, my);
  EXPECT_EQ(mx, 0);
  EXPECT_EQ(my, 9);
  grid.worldToMapEnforceBounds(0.55, 0.35, mx, my);
  EXPECT_EQ(mx, 5);
  EXPECT_EQ(my, 3);
}

TEST(Costmap2D, CellDistanceRoundsUp)
{
  Costmap2D grid(10, 10, 0.05, 0.0, 0.0);
  EXPECT_EQ(grid.cellDistance(0.55), 11u);
  EXPECT_EQ(grid.cellDistance(0.56), 12u);
  EXPECT_EQ(grid.cellDistance(0.0), 0u);
  EXPECT_EQ(grid.cellDistance(-1.0), 0u);
}

TEST(Costmap2D, ResizeAndResetUseTheDefaultValue)
{
  Costmap2D grid(4, 4, 1.0, 0.0, 0.0, 0);
  grid.setCost(1, 1, 200);
  grid.setDefaultValue(255);
  grid.resetMap(0, 0, 2, 2);
  EXPECT_EQ(grid.getCost(1, 1), 255);
  EXPECT_EQ(grid.getCost(2, 2), 0);
  grid.resizeMap(3, 2, 0.5, 1.0, 1.0);
  EXPECT_EQ(grid.getSizeInCellsX(), 3u);
  EXPECT_EQ(grid.getSizeInCellsY(), 2u);
  EXPECT_EQ(grid.getCost(2, 1), 255);
}

TEST(Costmap2D, UpdateOriginKeepsCellsAtTheirWorldPlace)
{
  Costmap2D grid(5, 5, 1.0, 0.0, 0.0, 0);
  grid.setCost(3, 2, 100);  // world centre (3.5, 2.5)
  grid.updateOrigin(2.0, 1.0);
  EXPECT_DOUBLE_EQ(grid.getOriginX(), 2.0);
  EXPECT_DOUBLE_EQ(grid.getOriginY(), 1.0);
  unsigned int mx = 0, my = 0;
  ASSERT_TRUE(grid.worldToMap(3.5, 2.5, mx, my));
  EXPECT_EQ(mx, 1u);
  EXPECT_EQ(my, 1u);
  EXPECT_EQ(grid.getCost(mx, my), 100);
  EXPECT_EQ(grid.getCost(4, 4), 0);  // came into view
}

TEST(Costmap2D, CopyIsDeepWithItsOwnLock)
{
  Costmap2D a(3, 3, 1.0, 0.0, 0.0, 1);
  Costmap2D b(a);
  b.setCost(0, 0, 9);
  EXPECT_EQ(a.getCost(0, 0), 1);
  EXPECT_NE(a.getMutex(), b.getMutex());
  Costmap2D::mutex_t::scoped_lock lock(*a.getMutex());
  Costmap2D::mutex_t::scoped_lock relock(*a.getMutex());  // recursive
  SUCCEED();
}
