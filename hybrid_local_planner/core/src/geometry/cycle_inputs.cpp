#include "hybrid_local_planner/geometry/cycle_inputs.h"

#include <cmath>
#include <sstream>

namespace hybrid_local_planner {
namespace geometry {

bool allFinite(double a, double b, double c) { return std::isfinite(a) && std::isfinite(b) && std::isfinite(c); }

std::string checkCycleInputs(const CostmapView& costmap, const Pose2D& pose, const Velocity2D& velocity) {
  if (costmap.empty()) {
    return "no costmap has been set (or it has no cells)";
  }
  if (!(std::isfinite(costmap.resolution) && costmap.resolution > 0.0) || !std::isfinite(costmap.origin_x) ||
      !std::isfinite(costmap.origin_y)) {
    return "the costmap resolution must be positive and finite and its origin finite";
  }
  if (!allFinite(pose.x, pose.y, pose.yaw)) {
    std::ostringstream out;
    out << "robot pose is not finite: x=" << pose.x << " y=" << pose.y << " yaw=" << pose.yaw;
    return out.str();
  }
  if (!allFinite(velocity.vx, velocity.vy, velocity.vth)) {
    std::ostringstream out;
    out << "robot velocity is not finite: vx=" << velocity.vx << " vy=" << velocity.vy << " vth=" << velocity.vth;
    return out.str();
  }
  return "";
}

}  // namespace geometry
}  // namespace hybrid_local_planner
