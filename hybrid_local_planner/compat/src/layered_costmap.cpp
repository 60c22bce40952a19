#include <costmap_2d/layered_costmap.h>

#include <utility>

namespace costmap_2d
{
LayeredCostmap::LayeredCostmap(std::string global_frame, bool rolling_window)
  : global_frame_(std::move(global_frame))
  , rolling_window_(rolling_window)
  , current_(false)
  , inscribed_radius_(0.0)
  , circumscribed_radius_(0.0)
{
}

void LayeredCostmap::setFootprint(const std::vector<geometry_msgs::Point>& footprint_spec)
{
  footprint_ = footprint_spec;
  calculateMinAndMaxDistances(footprint_, inscribed_radius_, circumscribed_radius_);
}
}  // namespace costmap_2d
