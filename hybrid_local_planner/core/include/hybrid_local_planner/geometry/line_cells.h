#pragma once

#include <cstdlib>

namespace hybrid_local_planner {
namespace geometry {

/**
 * Visits the cells of the Bresenham line from (x0, y0) to (x1, y1), both ends included, in order;
 * `visit(x, y)` returns false to stop early. Returns false when stopped early.
 */
template <typename Visitor>
bool visitLineCells(int x0, int y0, int x1, int y1, Visitor&& visit) {
  const int dx = std::abs(x1 - x0);
  const int dy = std::abs(y1 - y0);
  const int step_x = x1 >= x0 ? 1 : -1;
  const int step_y = y1 >= y0 ? 1 : -1;
  // The major axis advances every cell; the minor one when the accumulated error reaches the major length.
  const bool x_major = dx >= dy;
  const int major_length = x_major ? dx : dy;
  const int minor_length = x_major ? dy : dx;
  int error = major_length / 2;
  int x = x0;
  int y = y0;
  for (int i = 0; i <= major_length; ++i) {
    if (!visit(x, y)) {
      return false;
    }
    error += minor_length;
    if (error >= major_length) {
      error -= major_length;
      if (x_major) {
        y += step_y;
      } else {
        x += step_x;
      }
    }
    if (x_major) {
      x += step_x;
    } else {
      y += step_y;
    }
  }
  return true;
}

}  // namespace geometry
}  // namespace hybrid_local_planner
