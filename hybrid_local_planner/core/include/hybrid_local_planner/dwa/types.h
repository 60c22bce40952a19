#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace hybrid_local_planner {
namespace dwa {

/// Robot pose in the costmap frame: x, y in metres, yaw in radians.
struct Pose2D {
  /// x position (m).
  double x = 0.0;
  /// y position (m).
  double y = 0.0;
  /// Heading (rad).
  double yaw = 0.0;
};

/// Twist in the robot frame, as odometry reports it or as a command.
struct Velocity2D {
  /// Forward speed (m/s).
  double vx = 0.0;
  /// Leftward speed (m/s).
  double vy = 0.0;
  /// Angular speed (rad/s).
  double vth = 0.0;
};

/// One pose of a plan, in the costmap frame.
struct PlanPose {
  /// x position (m).
  double x = 0.0;
  /// y position (m).
  double y = 0.0;
  /// Heading (rad).
  double yaw = 0.0;
};

/// A point of the footprint polygon in the robot frame (x forward, y left, metres).
struct FootprintPoint {
  /// Forward coordinate (m).
  double x = 0.0;
  /// Leftward coordinate (m).
  double y = 0.0;
};

/// A plan: poses in order of travel.
using Plan = std::vector<PlanPose>;

/// Footprint polygon in the robot frame; the closing edge from the last point to the first is implied.
using Footprint = std::vector<FootprintPoint>;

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
