#pragma once

#include <memory>
#include <string>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/map_grid.h"
#include "hybrid_local_planner/dwa/trajectory_critic.h"

namespace hybrid_local_planner {
namespace dwa {

/// How a map-grid critic seeds its distance grid.
enum class MapGridMode {
  /// Every pose of the (first in-map run of the) plan is a seed: distance to the path.
  kPath,
  /// Only the last in-map pose of that run is a seed: distance to the local goal.
  kLocalGoal,
};

/**
 * Distance-grid critic (path, goal, goal-front, alignment). Each trajectory point, optionally moved x_shift along
 * its heading, must lie on the map (else -4); with stop_on_failure a point on an obstacle cell gives -3 and on an
 * unreachable cell -2. The score is the grid distance at the last point.
 */
class MapGridCritic : public TrajectoryCritic {
 public:
  /// A scored point is off the map.
  static constexpr double kOffMap = -4.0;
  /// stop_on_failure: a point lies on an obstacle grid cell.
  static constexpr double kOnObstacle = -3.0;
  /// stop_on_failure: a point lies on an unreachable grid cell.
  static constexpr double kUnreachable = -2.0;

  /**
   * @param name name used in messages
   * @param mode how the grid is seeded
   * @param stop_on_failure reject points on obstacle or unreachable cells
   * @param grid distance grid; may be shared with another critic that has the same targets
   * @param computes_grid whether prepare() of this critic computes the grid (false for a sharing critic)
   */
  MapGridCritic(std::string name, MapGridMode mode, bool stop_on_failure, std::shared_ptr<MapGrid> grid,
                bool computes_grid);

  std::string name() const override { return name_; }

  /// Recomputes the grid from the target poses (skipped when scale is 0 or the grid is owned by another critic).
  bool prepare() override;

  double score(const Trajectory& trajectory) const override;

  /// Costmap to read; must outlive the scoring.
  void setCostmap(const CostmapView* costmap) { costmap_ = costmap; }

  /// Plan the grid is seeded from.
  void setTargetPoses(const Plan& plan) { targets_ = plan; }

  /// Distance each point is moved forward along its heading before it is looked up (m).
  void setXShift(double x_shift) { x_shift_ = x_shift; }

  /// The distance grid.
  const MapGrid& grid() const { return *grid_; }

  /// Whether the last computation found a seed.
  bool seeded() const { return seeded_; }

 private:
  std::string name_;
  MapGridMode mode_;
  bool stop_on_failure_;
  std::shared_ptr<MapGrid> grid_;
  bool computes_grid_;
  const CostmapView* costmap_ = nullptr;
  Plan targets_;
  double x_shift_ = 0.0;
  bool seeded_ = false;
};

}  // namespace dwa
}  // namespace hybrid_local_planner
