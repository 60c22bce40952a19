#include "hybrid_local_planner/dwa/stop_rotate_controller.h"

#include <algorithm>
#include <cmath>

#include "hybrid_local_planner/geometry/angles.h"
#include "hybrid_local_planner/geometry/plan_utils.h"

namespace hybrid_local_planner {
namespace dwa {

using geometry::positionDistance;
using geometry::shortestAngularDistance;
using geometry::yawThroughQuaternion;
namespace {

double signOf(double value) { return value < 0.0 ? -1.0 : 1.0; }

}  // namespace

bool isStopped(const Velocity2D& odometry, double theta_stopped_vel, double trans_stopped_vel) {
  return std::fabs(odometry.vth) <= theta_stopped_vel && std::fabs(odometry.vx) <= trans_stopped_vel &&
         std::fabs(odometry.vy) <= trans_stopped_vel;
}

bool LatchedStopRotateController::isPositionReached(const Pose2D& pose, const PlanPose& goal,
                                                    const DwaParameters& params) {
  if ((latch_ && latched_) || positionDistance(pose, goal) <= params.xy_goal_tolerance) {
    latched_ = true;
    return true;
  }
  return false;
}

bool LatchedStopRotateController::isGoalReached(const Pose2D& pose, const Velocity2D& odometry, const PlanPose& goal,
                                                const DwaParameters& params) {
  if (!((latch_ && latched_) || positionDistance(pose, goal) <= params.xy_goal_tolerance)) {
    return false;
  }
  if (latch_) {
    latched_ = true;
  }
  const double goal_yaw = yawThroughQuaternion(goal.yaw);
  const double angle = shortestAngularDistance(yawThroughQuaternion(pose.yaw), goal_yaw);
  return std::fabs(angle) <= params.yaw_goal_tolerance &&
         isStopped(odometry, params.theta_stopped_vel, params.trans_stopped_vel);
}

StopRotateCommand LatchedStopRotateController::computeVelocityCommands(const Pose2D& pose, const Velocity2D& odometry,
                                                                       const PlanPose& goal,
                                                                       const DwaParameters& params, double sim_period,
                                                                       const TrajectoryCheck& check) {
  StopRotateCommand out;
  if (latch_) {
    latched_ = true;
  }
  const double yaw = yawThroughQuaternion(pose.yaw);
  const double goal_yaw = yawThroughQuaternion(goal.yaw);
  const double angle = shortestAngularDistance(yaw, goal_yaw);
  if (std::fabs(angle) <= params.yaw_goal_tolerance) {
    rotating_to_goal_ = false;
    out.ok = true;
    out.action = StopRotateAction::kArrived;
    return out;
  }
  const float acc_x = static_cast<float>(params.acc_lim_x);
  const float acc_y = static_cast<float>(params.acc_lim_y);
  const float acc_theta = static_cast<float>(params.acc_lim_theta);
  const double vel_yaw = yawThroughQuaternion(odometry.vth);
  const Float3 pos{static_cast<float>(pose.x), static_cast<float>(pose.y), static_cast<float>(yaw)};
  const Float3 vel{static_cast<float>(odometry.vx), static_cast<float>(odometry.vy), static_cast<float>(vel_yaw)};

  if (!rotating_to_goal_ && !isStopped(odometry, params.theta_stopped_vel, params.trans_stopped_vel)) {
    out.action = StopRotateAction::kStopping;
    const double vx = signOf(odometry.vx) * std::max(0.0, std::fabs(odometry.vx) - acc_x * sim_period);
    const double vy = signOf(odometry.vy) * std::max(0.0, std::fabs(odometry.vy) - acc_y * sim_period);
    const double vth = signOf(vel_yaw) * std::max(0.0, std::fabs(vel_yaw) - acc_theta * sim_period);
    if (check(pos, vel, {static_cast<float>(vx), static_cast<float>(vy), static_cast<float>(vth)})) {
      out.ok = true;
      out.cmd = {vx, vy, vth};
    }
    return out;
  }

  rotating_to_goal_ = true;
  out.action = StopRotateAction::kRotating;
  double v = std::min(params.max_vel_theta, std::max(params.min_vel_theta, std::fabs(angle)));
  const double max_acc_vel = std::fabs(vel_yaw) + acc_theta * sim_period;
  const double min_acc_vel = std::fabs(vel_yaw) - acc_theta * sim_period;
  v = std::min(std::max(std::fabs(v), min_acc_vel), max_acc_vel);
  // Never faster than what can still be braked to zero before the goal heading.
  const double max_speed_to_stop = std::sqrt(2 * acc_theta * std::fabs(angle));
  v = std::min(max_speed_to_stop, std::fabs(v));
  v = std::min(params.max_vel_theta, std::max(params.min_vel_theta, v));
  if (angle < 0) {
    v = -v;
  }
  if (check(pos, vel, {0.0f, 0.0f, static_cast<float>(v)})) {
    out.ok = true;
    out.cmd = {0.0, 0.0, v};
  }
  return out;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
