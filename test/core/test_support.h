#pragma once

#include <cstdint>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/types.h"

namespace hybrid_local_planner {
namespace dwa {
namespace testing_support {

/// A costmap that owns its cells, for tests.
struct TestCostmap {
  std::vector<std::uint8_t> cells;
  CostmapView view;

  TestCostmap(unsigned int size_x, unsigned int size_y, double resolution, double origin_x = 0.0,
              double origin_y = 0.0, std::uint8_t fill = 0)
      : cells(static_cast<std::size_t>(size_x) * size_y, fill) {
    view.size_x = size_x;
    view.size_y = size_y;
    view.resolution = resolution;
    view.origin_x = origin_x;
    view.origin_y = origin_y;
    view.data = cells.data();
  }

  void set(unsigned int mx, unsigned int my, std::uint8_t cost) { cells[static_cast<std::size_t>(my) * view.size_x + mx] = cost; }
};

/// Poses from (x0, y) to (x1, y) every `step` metres, yaw 0.
inline Plan straightPlan(double x0, double x1, double y, double step) {
  Plan plan;
  for (double x = x0; x <= x1 + 1e-9; x += step) {
    plan.push_back({x, y, 0.0});
  }
  return plan;
}

/// Square footprint of half side `h`.
inline Footprint squareFootprint(double h) { return {{-h, -h}, {-h, h}, {h, h}, {h, -h}}; }

}  // namespace testing_support
}  // namespace dwa
}  // namespace hybrid_local_planner
