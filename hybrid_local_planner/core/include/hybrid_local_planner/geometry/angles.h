#pragma once

namespace hybrid_local_planner {
namespace geometry {

/// Maps an angle to [0, 2π).
double normalizeAnglePositive(double angle);

/// Maps an angle to (-π, π].
double normalizeAngle(double angle);

/// Signed smallest rotation from `from` to `to`, in (-π, π].
double shortestAngularDistance(double from, double to);

/**
 * The yaw a reader gets back after the yaw was stored as a yaw-only quaternion (roll = pitch = 0) and read
 * with the usual yaw extraction: equal to the input up to rounding, and wrapped into (-π, π].
 * Poses and odometry reach the planner through quaternions, so the planner reads every yaw through this.
 */
double yawThroughQuaternion(double yaw);

}  // namespace geometry
}  // namespace hybrid_local_planner
