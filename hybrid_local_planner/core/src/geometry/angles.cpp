#include "hybrid_local_planner/geometry/angles.h"

#include <cmath>

namespace hybrid_local_planner {
namespace geometry {

double normalizeAnglePositive(double angle) {
  const double two_pi = 2.0 * M_PI;
  return std::fmod(std::fmod(angle, two_pi) + two_pi, two_pi);
}

double normalizeAngle(double angle) {
  const double positive = normalizeAnglePositive(angle);
  return positive > M_PI ? positive - 2.0 * M_PI : positive;
}

double shortestAngularDistance(double from, double to) { return normalizeAngle(to - from); }

double yawThroughQuaternion(double yaw) {
  const double half = yaw * 0.5;
  const double qz = std::sin(half);
  const double qw = std::cos(half);
  // x = y = 0: the general extraction atan2(2(xy + wz), w² + x² − y² − z²) reduces to this.
  return std::atan2(2.0 * (qw * qz), qw * qw - qz * qz);
}

}  // namespace geometry
}  // namespace hybrid_local_planner
