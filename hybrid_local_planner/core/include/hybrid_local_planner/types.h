#pragma once

#include <vector>

namespace hybrid_local_planner {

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

}  // namespace hybrid_local_planner
