#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace dwa {

// The plain types are shared by every planner of the package; DWA names them as its own.
using hybrid_local_planner::Footprint;
using hybrid_local_planner::FootprintPoint;
using hybrid_local_planner::Plan;
using hybrid_local_planner::PlanPose;
using hybrid_local_planner::Pose2D;
using hybrid_local_planner::Velocity2D;

/// Single-precision triple (x, y, θ) or (vx, vy, vθ): the precision the planner keeps poses and velocities in.
using Float3 = std::array<float, 3>;

/// A simulated trajectory: its commanded velocity, its sampled points and, once scored, its cost.
struct Trajectory {
  /// Commanded forward speed (m/s).
  float xv = 0.0f;
  /// Commanded leftward speed (m/s).
  float yv = 0.0f;
  /// Commanded angular speed (rad/s).
  float thetav = 0.0f;
  /// Simulation time step (s).
  double time_delta = 0.0;
  /// Total cost; negative when invalid, -1 before scoring.
  double cost = -1.0;
  /// Stored points (x, y, θ), starting at the current pose; the end pose at t = sim_time is not stored.
  std::vector<Float3> points;
  /// cos θ of each point (θ widened to double), filled by the generator so the critics need not recompute it;
  /// empty when not filled.
  std::vector<double> cos_theta;
  /// sin θ of each point, as cos_theta.
  std::vector<double> sin_theta;
};

/// cos and sin of the heading of point `i`, from the trajectory's cache when it has one.
inline void pointHeadingTrig(const Trajectory& trajectory, std::size_t i, double& cos_th, double& sin_th) {
  if (trajectory.cos_theta.size() == trajectory.points.size()) {
    cos_th = trajectory.cos_theta[i];
    sin_th = trajectory.sin_theta[i];
  } else {
    const double theta = trajectory.points[i][2];
    cos_th = std::cos(theta);
    sin_th = std::sin(theta);
  }
}

}  // namespace dwa
}  // namespace hybrid_local_planner
