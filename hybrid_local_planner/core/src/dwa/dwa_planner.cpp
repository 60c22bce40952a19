#include "hybrid_local_planner/dwa/dwa_planner.h"

#include <cmath>

#include "hybrid_local_planner/geometry/angles.h"

namespace hybrid_local_planner {
namespace dwa {

using geometry::yawThroughQuaternion;

Float3 toPlannerPose(const Pose2D& pose) {
  return {static_cast<float>(pose.x), static_cast<float>(pose.y), static_cast<float>(yawThroughQuaternion(pose.yaw))};
}

Float3 toPlannerVelocity(const Velocity2D& velocity) {
  return {static_cast<float>(velocity.vx), static_cast<float>(velocity.vy),
          static_cast<float>(yawThroughQuaternion(velocity.vth))};
}

DwaPlanner::DwaPlanner(const DwaParameters& params, double sim_period)
    : params_(params),
      sim_period_(sim_period),
      path_grid_(std::make_shared<MapGrid>()),
      goal_front_("goal_front", MapGridMode::kLocalGoal, false, std::make_shared<MapGrid>(), true),
      // Alignment and path have the same targets whenever alignment is scored, so they share one grid.
      alignment_("alignment", MapGridMode::kPath, false, path_grid_, false),
      path_("path", MapGridMode::kPath, true, path_grid_, true),
      goal_("goal", MapGridMode::kLocalGoal, true, std::make_shared<MapGrid>(), true),
      scorer_({&oscillation_, &obstacle_, &goal_front_, &alignment_, &path_, &goal_, &twirling_}) {
  obstacle_.setCostmap(&costmap_);
  goal_front_.setCostmap(&costmap_);
  alignment_.setCostmap(&costmap_);
  path_.setCostmap(&costmap_);
  goal_.setCostmap(&costmap_);
  reconfigure(params);
}

void DwaPlanner::reconfigure(const DwaParameters& params) {
  params_ = params;
  oscillation_.setResetDistances(params.oscillation_reset_dist, params.oscillation_reset_angle);
  goal_front_.setXShift(params.forward_point_distance);
  alignment_.setXShift(params.forward_point_distance);
  obstacle_.setScalingParams(params.max_vel_trans, params.max_scaling_factor, params.scaling_speed);
  obstacle_.setSumScores(params.sum_scores);
  applyScales();
}

void DwaPlanner::applyScales() {
  const double res = costmap_.resolution;
  const double path_scale = res * params_.path_distance_bias;
  const double goal_scale = res * params_.goal_distance_bias;
  path_.setScale(path_scale);
  alignment_.setScale(alignment_enabled_ ? path_scale : 0.0);
  goal_.setScale(goal_scale);
  goal_front_.setScale(goal_scale);
  obstacle_.setScale(params_.occdist_scale);
  twirling_.setScale(params_.twirling_scale);
}

void DwaPlanner::setCostmap(const CostmapView& costmap) {
  if (costmap.size_x != costmap_.size_x || costmap.size_y != costmap_.size_y) {
    critics_prepared_ = false;
  }
  const bool resolution_changed = costmap.resolution != costmap_.resolution;
  costmap_ = costmap;
  if (resolution_changed) {
    applyScales();
  }
}

void DwaPlanner::updatePlanAndLocalCosts(const Pose2D& pose, const Plan& local_plan, const Footprint& footprint) {
  local_plan_ = local_plan;
  obstacle_.setFootprint(footprint);
  path_.setTargetPoses(local_plan_);
  goal_.setTargetPoses(local_plan_);
  if (local_plan_.empty()) {
    return;
  }
  const PlanPose& end = local_plan_.back();
  const Float3 pos = toPlannerPose(pose);
  const double dx = pos[0] - end.x;
  const double dy = pos[1] - end.y;
  const double sq_dist = dx * dx + dy * dy;

  // The nose is drawn to a point beyond the plan end, along the direction from the robot to the end.
  Plan front_plan = local_plan_;
  const double angle_to_goal = std::atan2(end.y - pos[1], end.x - pos[0]);
  front_plan.back().x = front_plan.back().x + params_.forward_point_distance * std::cos(angle_to_goal);
  front_plan.back().y = front_plan.back().y + params_.forward_point_distance * std::sin(angle_to_goal);
  goal_front_.setTargetPoses(front_plan);

  const double fpd = params_.forward_point_distance;
  alignment_enabled_ = sq_dist > fpd * fpd * params_.cheat_factor;
  if (alignment_enabled_) {
    alignment_.setTargetPoses(local_plan_);
  }
  applyScales();
}

Float3 DwaPlanner::localGoal() const {
  const PlanPose& end = local_plan_.back();
  return {static_cast<float>(end.x), static_cast<float>(end.y), static_cast<float>(yawThroughQuaternion(end.yaw))};
}

bool DwaPlanner::prepareCritics() {
  critics_prepared_ = scorer_.prepare();
  return critics_prepared_;
}

BestPath DwaPlanner::findBestPath(const Pose2D& pose, const Velocity2D& velocity,
                                  std::vector<SampleRecord>* all_samples) {
  BestPath out;
  if (costmap_.empty()) {
    out.message = "no costmap has been set";
    return out;
  }
  if (local_plan_.empty()) {
    out.message = "the local plan is empty";
    return out;
  }
  const Float3 pos = toPlannerPose(pose);
  const Float3 vel = toPlannerVelocity(velocity);
  generator_.initialise(pos, vel, localGoal(), params_, sim_period_);
  out.sample_count = generator_.samples().size();
  result_.cost = -7.0;
  if (!prepareCritics()) {
    out.message = "a critic failed to prepare";
    return out;
  }
  scorer_.findBestTrajectory(generator_, result_, all_samples);
  oscillation_.update(pos, result_, params_.min_vel_trans);
  out.cost = result_.cost;
  if (result_.cost < 0.0) {
    out.message = "no valid trajectory among " + std::to_string(out.sample_count) + " velocity samples";
    return out;
  }
  out.valid = true;
  out.cmd = {result_.xv, result_.yv, result_.thetav};
  out.points = result_.points;
  return out;
}

bool DwaPlanner::checkTrajectory(const Float3& pose, const Float3& velocity, const Float3& sample) {
  oscillation_.reset();
  if (local_plan_.empty() || costmap_.empty()) {
    return false;
  }
  generator_.initialise(pose, velocity, localGoal(), params_, sim_period_);
  Trajectory trajectory;
  generator_.generate(sample, trajectory);
  return scorer_.scoreTrajectory(trajectory, -1.0) >= 0.0;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
