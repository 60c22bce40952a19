#include "hybrid_local_planner/dwa/map_grid_critic.h"

#include <cmath>
#include <utility>

namespace hybrid_local_planner {
namespace dwa {

MapGridCritic::MapGridCritic(std::string name, MapGridMode mode, bool stop_on_failure, std::shared_ptr<MapGrid> grid,
                             bool computes_grid)
    : name_(std::move(name)),
      mode_(mode),
      stop_on_failure_(stop_on_failure),
      grid_(std::move(grid)),
      computes_grid_(computes_grid) {}

bool MapGridCritic::prepare() {
  if (!computes_grid_ || scale() == 0.0 || costmap_ == nullptr) {
    return true;
  }
  seeded_ = mode_ == MapGridMode::kPath ? grid_->computeFromPath(*costmap_, targets_)
                                        : grid_->computeFromLocalGoal(*costmap_, targets_);
  return true;
}

double MapGridCritic::score(const Trajectory& trajectory) const {
  const CostmapView& map = *costmap_;
  const MapGrid& grid = *grid_;
  if (grid.sizeX() != map.size_x || grid.sizeY() != map.size_y) {
    // The grid was not computed for this costmap; no point can be looked up.
    return trajectory.points.empty() ? 0.0 : kOffMap;
  }
  const std::uint32_t obstacle = static_cast<std::uint32_t>(map.cellCount());
  const std::uint32_t unreachable = obstacle + 1;
  std::uint32_t last = 0;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const Float3& p = trajectory.points[i];
    double px = p[0];
    double py = p[1];
    if (x_shift_ != 0.0) {
      double cos_th = 0.0;
      double sin_th = 0.0;
      pointHeadingTrig(trajectory, i, cos_th, sin_th);
      px = px + x_shift_ * cos_th;
      py = py + x_shift_ * sin_th;
    }
    unsigned int mx = 0;
    unsigned int my = 0;
    if (!map.worldToMap(px, py, mx, my)) {
      return kOffMap;
    }
    last = grid.rawDistance(mx, my);
    if (stop_on_failure_) {
      if (last == obstacle) {
        return kOnObstacle;
      }
      if (last == unreachable) {
        return kUnreachable;
      }
    }
  }
  return static_cast<double>(last);
}

}  // namespace dwa
}  // namespace hybrid_local_planner
