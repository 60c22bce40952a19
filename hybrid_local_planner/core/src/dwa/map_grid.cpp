#include "hybrid_local_planner/dwa/map_grid.h"

#include <algorithm>

#include "hybrid_local_planner/geometry/plan_utils.h"

namespace hybrid_local_planner {
namespace dwa {

using geometry::WorldBox;
using geometry::costmapBox;
using geometry::visitDensifiedPlan;

namespace {

/// Calls visit(mx, my) for each cell of the densified plan's first run of cells that lie on the
/// costmap and are not unknown; false when the plan has no such cell.
template <typename Visit>
bool visitFirstKnownRun(const CostmapView& costmap, const Plan& plan, Visit&& visit) {
  bool started = false;
  const WorldBox box = costmapBox(costmap, costmap.resolution);
  visitDensifiedPlan(plan, costmap.resolution, [&](double x, double y) {
    unsigned int mx = 0;
    unsigned int my = 0;
    if (costmap.worldToMap(x, y, mx, my) && costmap.getCost(mx, my) != cost_values::kNoInformation) {
      visit(mx, my);
      started = true;
      return true;
    }
    return !started;
  }, &box);
  return started;
}

}  // namespace

void MapGrid::reset(const CostmapView& costmap) {
  size_x_ = costmap.size_x;
  size_y_ = costmap.size_y;
  cell_count_ = costmap.cellCount();
  distance_.assign(cell_count_, static_cast<std::uint32_t>(cell_count_ + 1));
  queue_.clear();
  queue_.reserve(cell_count_);
  seed_count_ = 0;
}

void MapGrid::seed(std::size_t index, unsigned int mx) {
  distance_[index] = 0;
  queue_.push_back({static_cast<std::uint32_t>(index), mx});
  ++seed_count_;
}

bool MapGrid::computeFromPath(const CostmapView& costmap, const Plan& plan) {
  reset(costmap);
  const bool found = visitFirstKnownRun(costmap, plan, [&](unsigned int mx, unsigned int my) {
    seed(costmap.index(mx, my), mx);
  });
  if (!found) {
    return false;
  }
  propagate(costmap);
  return true;
}

bool MapGrid::computeFromLocalGoal(const CostmapView& costmap, const Plan& plan) {
  reset(costmap);
  unsigned int goal_mx = 0;
  unsigned int goal_my = 0;
  const bool found = visitFirstKnownRun(costmap, plan, [&](unsigned int mx, unsigned int my) {
    goal_mx = mx;
    goal_my = my;
  });
  if (!found) {
    return false;
  }
  costmap.mapToWorld(goal_mx, goal_my, goal_x_, goal_y_);
  seed(costmap.index(goal_mx, goal_my), goal_mx);
  propagate(costmap);
  return true;
}

void MapGrid::propagate(const CostmapView& costmap) {
  // A cell is marked once its distance differs from the unreachable value: seeds hold 0, reached cells their hop
  // count, and obstacle cells next to the reached region the obstacle value.
  const std::uint32_t obstacle = static_cast<std::uint32_t>(cell_count_);
  const std::uint32_t unmarked = obstacle + 1;
  const std::uint8_t* cost = costmap.data;
  const std::uint32_t sx = size_x_;
  const std::uint32_t last_col = size_x_ - 1;
  const std::uint32_t last_row_start = static_cast<std::uint32_t>(cell_count_) - sx;
  std::uint32_t* dist = distance_.data();
  auto visit = [&](std::uint32_t to, std::uint32_t to_x, std::uint32_t next_distance) {
    if (dist[to] != unmarked) {
      return;
    }
    if (cost[to] >= cost_values::kInscribedInflatedObstacle) {
      dist[to] = obstacle;
      return;
    }
    dist[to] = next_distance;
    queue_.push_back({to, to_x});
  };
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const QueuedCell cell = queue_[head];
    const std::uint32_t next_distance = dist[cell.index] + 1;
    if (cell.x > 0) visit(cell.index - 1, cell.x - 1, next_distance);
    if (cell.x < last_col) visit(cell.index + 1, cell.x + 1, next_distance);
    if (cell.index >= sx) visit(cell.index - sx, cell.x, next_distance);
    if (cell.index < last_row_start) visit(cell.index + sx, cell.x, next_distance);
  }
}

}  // namespace dwa
}  // namespace hybrid_local_planner
