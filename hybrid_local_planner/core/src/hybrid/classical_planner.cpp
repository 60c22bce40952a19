#include "hybrid_local_planner/hybrid/classical_planner.h"

namespace hybrid_local_planner {
namespace hybrid {

VelocityLimits velocityLimitsOf(const dwa::DwaParameters& params) {
  VelocityLimits limits;
  limits.max_vel_x = params.max_vel_x;
  limits.min_vel_x = params.min_vel_x;
  limits.max_vel_trans = params.max_vel_trans;
  limits.max_vel_theta = params.max_vel_theta;
  limits.acc_lim_x = params.acc_lim_x;
  limits.acc_lim_theta = params.acc_lim_theta;
  return limits;
}

DwaClassicalPlanner::DwaClassicalPlanner(const dwa::DwaParameters& params, double sim_period)
    : dwa_(params, sim_period) {}

void DwaClassicalPlanner::setPlan(const Plan& plan) { dwa_.setPlan(plan); }

void DwaClassicalPlanner::updatePlan(const Plan& plan) { dwa_.updateGlobalPlan(plan); }

void DwaClassicalPlanner::setCostmap(const CostmapView& costmap) { dwa_.setCostmap(costmap); }

void DwaClassicalPlanner::setFootprint(const Footprint& footprint) { dwa_.setFootprint(footprint); }

ClassicalCommand DwaClassicalPlanner::computeCommand(const Pose2D& pose, const Velocity2D& velocity) {
  last_result_ = dwa_.computeVelocityCommands(pose, velocity);
  ClassicalCommand out;
  out.valid = last_result_.valid;
  out.cmd = last_result_.cmd;
  out.message = last_result_.message;
  out.goal_handling = last_result_.mode == dwa::ControlMode::kStopRotate;
  out.source = dwa::controlModeName(last_result_.mode);
  out.local_plan = last_result_.local_plan;
  out.trajectory.reserve(last_result_.trajectory.size());
  for (const dwa::Float3& p : last_result_.trajectory) {
    out.trajectory.push_back({p[0], p[1], p[2]});
  }
  return out;
}

bool DwaClassicalPlanner::isGoalReached(const Pose2D& pose, const Velocity2D& velocity) {
  return dwa_.isGoalReached(pose, velocity);
}

VelocityLimits DwaClassicalPlanner::velocityLimits() const { return velocityLimitsOf(dwa_.parameters()); }

double DwaClassicalPlanner::controlPeriod() const { return dwa_.simPeriod(); }

}  // namespace hybrid
}  // namespace hybrid_local_planner
