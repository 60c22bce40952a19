/**
 * @file layered_costmap.h
 * @brief costmap_2d::LayeredCostmap (compatibility subset): the grid a Costmap2DROS owns, with
 *        its footprint radii. This subset has no layer plugins: the grid is fed whole.
 */
#ifndef COSTMAP_2D_LAYERED_COSTMAP_H_
#define COSTMAP_2D_LAYERED_COSTMAP_H_

#include <string>
#include <vector>

#include <costmap_2d/costmap_2d.h>
#include <costmap_2d/footprint.h>

namespace costmap_2d
{
/** @brief The master grid and footprint of a Costmap2DROS. */
class LayeredCostmap
{
public:
  /**
   * @param global_frame Frame of the grid.
   * @param rolling_window Whether the grid follows the robot.
   */
  LayeredCostmap(std::string global_frame, bool rolling_window);

  /** @brief The master grid. */
  Costmap2D* getCostmap()
  {
    return &costmap_;
  }
  /** @brief Frame of the grid. */
  std::string getGlobalFrameID() const
  {
    return global_frame_;
  }
  /** @brief Whether the grid follows the robot. */
  bool isRolling() const
  {
    return rolling_window_;
  }
  /** @brief Whether the grid holds data that is recent enough. */
  bool isCurrent() const
  {
    return current_;
  }
  /** @brief Set by the owner whenever the data is refreshed or goes stale. */
  void setCurrent(bool current)
  {
    current_ = current;
  }
  /** @brief Set the footprint and recompute its inscribed and circumscribed radii. */
  void setFootprint(const std::vector<geometry_msgs::Point>& footprint_spec);
  /** @brief The footprint (robot frame, padded). */
  const std::vector<geometry_msgs::Point>& getFootprint() const
  {
    return footprint_;
  }
  /** @brief Radius of the largest circle inside the footprint. */
  double getInscribedRadius() const
  {
    return inscribed_radius_;
  }
  /** @brief Radius of the smallest circle around the footprint. */
  double getCircumscribedRadius() const
  {
    return circumscribed_radius_;
  }

private:
  Costmap2D costmap_;
  std::string global_frame_;
  bool rolling_window_;
  bool current_;
  std::vector<geometry_msgs::Point> footprint_;
  double inscribed_radius_;
  double circumscribed_radius_;
};
}  // namespace costmap_2d

#endif  // COSTMAP_2D_LAYERED_COSTMAP_H_
