#pragma once

#include <cstdint>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {

/**
 * Distance grid of the map-grid critics: for every costmap cell the 4-connected hop count from the nearest seed
 * cell, going around lethal, inscribed and unknown cells. Obstacle cells next to the reached region read
 * obstacleDistance() (W·H); cells never reached read unreachableDistance() (W·H + 1).
 */
class MapGrid {
 public:
  /// Distance value of an obstacle cell: the number of cells.
  double obstacleDistance() const { return static_cast<double>(cell_count_); }

  /// Distance value of a cell the propagation never reached: number of cells + 1.
  double unreachableDistance() const { return static_cast<double>(cell_count_) + 1.0; }

  /**
   * Path mode: seeds every pose of the first contiguous run of densified plan poses that lie on a known cell
   * (lethal and inscribed cells are accepted as seeds), then propagates. Returns false (and leaves every cell
   * unreachable) when no pose lies on a known cell.
   */
  bool computeFromPath(const CostmapView& costmap, const Plan& plan);

  /**
   * Local-goal mode: seeds only the last pose of the first contiguous run of densified plan poses on known cells,
   * and records that cell's centre as the local goal, then propagates. Returns false when there is no such pose.
   */
  bool computeFromLocalGoal(const CostmapView& costmap, const Plan& plan);

  /// True once computed for a costmap (whether or not a seed was found).
  bool computed() const { return cell_count_ != 0; }

  /// Width in cells of the grid as last computed.
  unsigned int sizeX() const { return size_x_; }

  /// Height in cells of the grid as last computed.
  unsigned int sizeY() const { return size_y_; }

  /// Distance value of cell (mx, my).
  double distance(unsigned int mx, unsigned int my) const {
    return static_cast<double>(distance_[static_cast<std::size_t>(my) * size_x_ + mx]);
  }

  /// Raw distance of cell (mx, my) as an integer (obstacle = W·H, unreachable = W·H + 1).
  std::uint32_t rawDistance(unsigned int mx, unsigned int my) const {
    return distance_[static_cast<std::size_t>(my) * size_x_ + mx];
  }

  /// Centre of the local-goal cell (local-goal mode only, when a seed was found).
  double localGoalX() const { return goal_x_; }

  /// Centre of the local-goal cell (local-goal mode only, when a seed was found).
  double localGoalY() const { return goal_y_; }

  /// Number of seed cells queued by the last computation (duplicates counted).
  std::size_t seedCount() const { return seed_count_; }

 private:
  void reset(const CostmapView& costmap);
  /// A queued cell: its index and its column.
  struct QueuedCell {
    std::uint32_t index;
    std::uint32_t x;
  };

  void seed(std::size_t index, unsigned int mx);
  void propagate(const CostmapView& costmap);

  unsigned int size_x_ = 0;
  unsigned int size_y_ = 0;
  std::size_t cell_count_ = 0;
  std::vector<std::uint32_t> distance_;
  std::vector<QueuedCell> queue_;
  std::size_t seed_count_ = 0;
  double goal_x_ = 0.0;
  double goal_y_ = 0.0;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
