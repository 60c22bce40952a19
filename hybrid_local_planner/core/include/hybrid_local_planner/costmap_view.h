#pragma once

#include <cstddef>
#include <cstdint>

namespace hybrid_local_planner {

/// Cost values with the meaning costmap_2d gives them.
namespace cost_values {
/// Cell whose state is unknown.
constexpr std::uint8_t kNoInformation = 255;
/// Cell occupied by an obstacle.
constexpr std::uint8_t kLethalObstacle = 254;
/// Cell within the robot's inscribed radius of an obstacle.
constexpr std::uint8_t kInscribedInflatedObstacle = 253;
/// Cell with no cost at all.
constexpr std::uint8_t kFreeSpace = 0;
}  // namespace cost_values

/**
 * Non-owning view of a 2-D cost grid with costmap_2d::Costmap2D semantics.
 *
 * Cell (mx, my) covers world x in [origin_x + mx·res, origin_x + (mx+1)·res) and the same for y; the cells are
 * stored row by row, index = my·size_x + mx. The owner of `data` keeps it alive and unchanged while the view is
 * used, so a ROS adapter can wrap Costmap2D::getCharMap() without copying.
 */
struct CostmapView {
  /// Width of the grid in cells.
  unsigned int size_x = 0;
  /// Height of the grid in cells.
  unsigned int size_y = 0;
  /// Edge length of one cell in metres.
  double resolution = 0.0;
  /// World x (m) of the outer corner of cell (0, 0).
  double origin_x = 0.0;
  /// World y (m) of the outer corner of cell (0, 0).
  double origin_y = 0.0;
  /// size_x·size_y cost values, row-major; not owned.
  const std::uint8_t* data = nullptr;

  /// True when the view has no cells or no data to read.
  bool empty() const { return data == nullptr || size_x == 0 || size_y == 0; }

  /// Number of cells.
  std::size_t cellCount() const { return static_cast<std::size_t>(size_x) * size_y; }

  /// Linear index of cell (mx, my).
  std::size_t index(unsigned int mx, unsigned int my) const { return static_cast<std::size_t>(my) * size_x + mx; }

  /// Cost of cell (mx, my); the cell must lie inside the grid.
  std::uint8_t getCost(unsigned int mx, unsigned int my) const { return data[index(mx, my)]; }

  /**
   * World point to cell, as Costmap2D::worldToMap: false left of or below the origin, otherwise the cell index
   * is the truncated quotient, and false again when it is beyond the grid. A non-finite input gives false.
   */
  bool worldToMap(double wx, double wy, unsigned int& mx, unsigned int& my) const {
    if (wx < origin_x || wy < origin_y) {
      return false;
    }
    const double cx = (wx - origin_x) / resolution;
    const double cy = (wy - origin_y) / resolution;
    // For non-negative values truncation keeps "cell < size" equivalent to "quotient < size"; NaN fails here.
    if (!(cx < static_cast<double>(size_x)) || !(cy < static_cast<double>(size_y))) {
      return false;
    }
    mx = static_cast<unsigned int>(static_cast<int>(cx));
    my = static_cast<unsigned int>(static_cast<int>(cy));
    return true;
  }

  /// World coordinates of the centre of cell (mx, my), as Costmap2D::mapToWorld.
  void mapToWorld(unsigned int mx, unsigned int my, double& wx, double& wy) const {
    wx = origin_x + (mx + 0.5) * resolution;
    wy = origin_y + (my + 0.5) * resolution;
  }
};

}  // namespace hybrid_local_planner
