#include "hybrid_local_planner/dwa/map_grid.h"

#include <algorithm>

#include "hybrid_local_planner/dwa/plan_utils.h"

namespace hybrid_local_planner {
namespace dwa {

void MapGrid::reset(const CostmapView& costmap) {
  size_x_ = costmap.size_x;
  size_y_ = costmap.size_y;
  cell_count_ = costmap.cellCount();
  distance_.assign(cell_count_, static_cast<std::uint32_t>(cell_count_ + 1));
  marked_.assign(cell_count_, 0);
  queue_.clear();
  queue_.reserve(cell_count_);
  seed_count_ = 0;
}

void MapGrid::seed(std::size_t index) {
  distance_[index] = 0;
  marked_[index] = 1;
  queue_.push_back(static_cast<std::uint32_t>(index));
  ++seed_count_;
}

bool MapGrid::computeFromPath(const CostmapView& costmap, const Plan& plan) {
  reset(costmap);
  bool started = false;
  visitDensifiedPlan(plan, costmap.resolution, [&](double x, double y) {
    unsigned int mx = 0;
    unsigned int my = 0;
    if (costmap.worldToMap(x, y, mx, my) && costmap.getCost(mx, my) != cost_values::kNoInformation) {
      seed(costmap.index(mx, my));
      started = true;
      return true;
    }
    return !started;
  });
  if (!started) {
    return false;
  }
  propagate(costmap);
  return true;
}

bool MapGrid::computeFromLocalGoal(const CostmapView& costmap, const Plan& plan) {
  reset(costmap);
  bool started = false;
  unsigned int goal_mx = 0;
  unsigned int goal_my = 0;
  visitDensifiedPlan(plan, costmap.resolution, [&](double x, double y) {
    unsigned int mx = 0;
    unsigned int my = 0;
    if (costmap.worldToMap(x, y, mx, my) && costmap.getCost(mx, my) != cost_values::kNoInformation) {
      goal_mx = mx;
      goal_my = my;
      started = true;
      return true;
    }
    return !started;
  });
  if (!started) {
    return false;
  }
  costmap.mapToWorld(goal_mx, goal_my, goal_x_, goal_y_);
  seed(costmap.index(goal_mx, goal_my));
  propagate(costmap);
  return true;
}

void MapGrid::propagate(const CostmapView& costmap) {
  const std::uint32_t obstacle = static_cast<std::uint32_t>(cell_count_);
  const std::uint8_t* cost = costmap.data;
  const std::size_t sx = size_x_;
  const unsigned int last_col = size_x_ - 1;
  const unsigned int last_row = size_y_ - 1;
  std::uint32_t* dist = distance_.data();
  std::uint8_t* marked = marked_.data();
  // Unmarked neighbours of the popped cell: obstacles get the obstacle value and stop there, others get +1.
  auto visit = [&](std::size_t from, std::size_t to) {
    if (marked[to]) {
      return;
    }
    marked[to] = 1;
    if (cost[to] >= cost_values::kInscribedInflatedObstacle) {
      dist[to] = obstacle;
      return;
    }
    const std::uint32_t candidate = dist[from] + 1;
    if (candidate < dist[to]) {
      dist[to] = candidate;
    }
    queue_.push_back(static_cast<std::uint32_t>(to));
  };
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const std::size_t index = queue_[head];
    const unsigned int cx = static_cast<unsigned int>(index % sx);
    const unsigned int cy = static_cast<unsigned int>(index / sx);
    if (cx > 0) visit(index, index - 1);
    if (cx < last_col) visit(index, index + 1);
    if (cy > 0) visit(index, index - sx);
    if (cy < last_row) visit(index, index + sx);
  }
}

}  // namespace dwa
}  // namespace hybrid_local_planner
