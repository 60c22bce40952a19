// Tests of the compatibility footprint helpers.
#include <gtest/gtest.h>

#include <cmath>

#include <costmap_2d/footprint.h>

namespace
{
geometry_msgs::Point pt(double x, double y)
{
  geometry_msgs::Point p;
  p.x = x;
  p.y = y;
  return p;
}

std::vector<geometry_msgs::Point> jackal()
{
  return { pt(-0.254, -0.215), pt(-0.254, 0.215), pt(0.254, 0.215), pt(0.254, -0.215) };
}
}  // namespace

TEST(Footprint, MinAndMaxDistancesOfARectangle)
{
  double min_dist = 0, max_dist = 0;
  costmap_2d::calculateMinAndMaxDistances(jackal(), min_dist, max_dist);
  EXPECT_NEAR(min_dist, 0.215, 1e-12);
  EXPECT_NEAR(max_dist, std::hypot(0.254, 0.215), 1e-12);
}

TEST(Footprint, RadiusGivesSixteenVerticesOnTheCircle)
{
  const auto fp = costmap_2d::makeFootprintFromRadius(0.3);
  ASSERT_EQ(fp.size(), 16u);
  EXPECT_NEAR(fp[0].x, 0.3, 1e-12);
  EXPECT_NEAR(fp[0].y, 0.0, 1e-12);
  EXPECT_NEAR(fp[4].x, 0.0, 1e-12);
  EXPECT_NEAR(fp[4].y, 0.3, 1e-12);
  for (const auto& p : fp)
    EXPECT_NEAR(std::hypot(p.x, p.y), 0.3, 1e-12);
}

TEST(Footprint, PaddingMovesCoordinatesAwayFromZeroBySign)
{
  std::vector<geometry_msgs::Point> fp = { pt(0.2, -0.1), pt(0.0, 0.3), pt(-0.2, 0.0) };
  costmap_2d::padFootprint(fp, 0.01);
  EXPECT_DOUBLE_EQ(fp[0].x, 0.21);
  EXPECT_DOUBLE_EQ(fp[0].y, -0.11);
  EXPECT_DOUBLE_EQ(fp[1].x, 0.0);
  EXPECT_DOUBLE_EQ(fp[1].y, 0.31);
  EXPECT_DOUBLE_EQ(fp[2].x, -0.21);
  EXPECT_DOUBLE_EQ(fp[2].y, 0.0);
  // The 16-gon's 90-degree vertex has cos() ~ 6e-17 > 0, so padding moves its x too.
  auto circle = costmap_2d::makeFootprintFromRadius(0.3);
  costmap_2d::padFootprint(circle, 0.01);
  EXPECT_NEAR(circle[4].x, 0.01, 1e-12);
}

TEST(Footprint, TransformRotatesThenTranslates)
{
  std::vector<geometry_msgs::Point> out;
  costmap_2d::transformFootprint(1.0, 2.0, M_PI / 2, { pt(0.5, 0.0), pt(0.0, 0.25) }, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_NEAR(out[0].x, 1.0, 1e-12);
  EXPECT_NEAR(out[0].y, 2.5, 1e-12);
  EXPECT_NEAR(out[1].x, 0.75, 1e-12);
  EXPECT_NEAR(out[1].y, 2.0, 1e-12);
}

TEST(Footprint, ParsesFootprintStrings)
{
  std::vector<geometry_msgs::Point> fp;
  ASSERT_TRUE(costmap_2d::makeFootprintFromString("[[-0.254, -0.215], [-0.254, 0.215], [0.254,0.215],[0.254,-0.215]]", fp));
  ASSERT_EQ(fp.size(), 4u);
  EXPECT_DOUBLE_EQ(fp[2].x, 0.254);
  EXPECT_DOUBLE_EQ(fp[3].y, -0.215);
}

TEST(Footprint, RejectsMalformedFootprintStrings)
{
  std::vector<geometry_msgs::Point> fp;
  EXPECT_FALSE(costmap_2d::makeFootprintFromString("[[1, 2], [3, 4]]", fp));         // two points
  EXPECT_FALSE(costmap_2d::makeFootprintFromString("[[1, 2], [3], [5, 6]]", fp));    // short pair
  EXPECT_FALSE(costmap_2d::makeFootprintFromString("[[1, 2], [3, 4], [5, 6]", fp));  // unbalanced
  EXPECT_FALSE(costmap_2d::makeFootprintFromString("[[1, x], [3, 4], [5, 6]]", fp)); // not a number
  EXPECT_FALSE(costmap_2d::makeFootprintFromString("[[[1, 2]], [3, 4], [5, 6]]", fp));
  EXPECT_TRUE(fp.empty());
}

TEST(Footprint, PolygonRoundTrip)
{
  const auto polygon = costmap_2d::toPolygon(jackal());
  ASSERT_EQ(polygon.points.size(), 4u);
  const auto back = costmap_2d::toPointVector(polygon);
  EXPECT_NEAR(back[1].y, 0.215, 1e-6);  // Point32 is single precision
}
