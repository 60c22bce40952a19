#include "hybrid_local_planner/dwa/local_planner.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hybrid_local_planner/geometry/cycle_inputs.h"
#include "hybrid_local_planner/geometry/plan_utils.h"

namespace hybrid_local_planner {
namespace dwa {

using geometry::cropPlanToWindow;
using geometry::localWindowRadius;
using geometry::prunePlan;
namespace {

std::string formatPoint(double x, double y) {
  std::ostringstream out;
  out.precision(6);
  out << "(" << x << ", " << y << ")";
  return out.str();
}

}  // namespace

double simPeriodFromControllerFrequency(bool found, double controller_frequency) {
  if (found && std::isfinite(controller_frequency) && controller_frequency > 0.0) {
    return 1.0 / controller_frequency;
  }
  return kDefaultSimPeriod;
}

const char* controlModeName(ControlMode mode) { return mode == ControlMode::kDwa ? "dwa" : "stop_rotate"; }

const char* stopRotateActionName(StopRotateAction action) {
  switch (action) {
    case StopRotateAction::kArrived:
      return "arrived";
    case StopRotateAction::kStopping:
      return "stopping";
    case StopRotateAction::kRotating:
      return "rotating";
  }
  return "unknown";
}

DwaLocalPlanner::DwaLocalPlanner(const DwaParameters& params, double sim_period)
    : planner_(DwaParameters{}, kDefaultSimPeriod) {
  std::vector<std::string> warnings = setParameters(params);
  std::vector<std::string> period_warnings = setSimPeriod(sim_period);
  warnings.insert(warnings.end(), period_warnings.begin(), period_warnings.end());
  warnings_ = warnings;
}

std::vector<std::string> DwaLocalPlanner::setParameters(DwaParameters params) {
  warnings_ = validateParameters(params);
  planner_.reconfigure(params);
  controller_.setLatchXyGoalTolerance(params.latch_xy_goal_tolerance);
  return warnings_;
}

std::vector<std::string> DwaLocalPlanner::setSimPeriod(double sim_period) {
  std::vector<std::string> warnings;
  if (!std::isfinite(sim_period) || sim_period <= 0.0) {
    std::ostringstream out;
    out << "sim_period " << sim_period << " s is not a positive finite period; using " << kDefaultSimPeriod << " s";
    warnings.push_back(out.str());
    sim_period = kDefaultSimPeriod;
  }
  planner_.setSimPeriod(sim_period);
  warnings_ = warnings;
  return warnings;
}

void DwaLocalPlanner::setPlan(const Plan& plan) {
  global_plan_ = plan;
  pruned_count_ = 0;
  controller_.resetLatching();
  planner_.resetOscillationFlags();
}

void DwaLocalPlanner::updateGlobalPlan(const Plan& plan) {
  const std::size_t skip = std::min(pruned_count_, plan.size());
  global_plan_.assign(plan.begin() + static_cast<std::ptrdiff_t>(skip), plan.end());
}

std::string DwaLocalPlanner::checkInputs(const Pose2D& pose, const Velocity2D& velocity) const {
  const CostmapView& map = planner_.costmap();
  const std::string basic = geometry::checkCycleInputs(map, pose, velocity);
  if (!basic.empty()) {
    return basic;
  }
  if (footprint_.empty()) {
    return "the robot footprint is empty";
  }
  for (const FootprintPoint& p : footprint_) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      return "the robot footprint has a non-finite point";
    }
  }
  if (global_plan_.empty()) {
    return "the global plan is empty";
  }
  for (std::size_t i = 0; i < global_plan_.size(); ++i) {
    const PlanPose& p = global_plan_[i];
    if (!geometry::allFinite(p.x, p.y, p.yaw)) {
      return "global plan pose " + std::to_string(i) + " is not finite";
    }
  }
  unsigned int mx = 0;
  unsigned int my = 0;
  if (!map.worldToMap(pose.x, pose.y, mx, my)) {
    std::ostringstream out;
    out << "robot position " << formatPoint(pose.x, pose.y) << " lies outside the costmap, which covers x "
        << map.origin_x << " to " << map.origin_x + map.size_x * map.resolution << " and y " << map.origin_y << " to "
        << map.origin_y + map.size_y * map.resolution;
    return out.str();
  }
  return "";
}

std::string DwaLocalPlanner::describeFailure(const BestPath& best) const {
  if (planner_.pathCritic().scale() != 0.0 && !planner_.pathCritic().seeded()) {
    return "no pose of the local plan lies on a known cell of the costmap (plan off the costmap or in unknown "
           "space); every trajectory is unreachable";
  }
  const SampleOutcomes& o = planner_.lastOutcomes();
  std::ostringstream out;
  out << "no valid trajectory among " << best.sample_count << " velocity samples (";
  out << o.rejected << " rejected by the generator";
  const char* names[10] = {"other",
                           "",
                           "on an unreachable grid cell",
                           "on an obstacle grid cell",
                           "off the map",
                           "forbidden by oscillation flags",
                           "footprint in collision or off the map",
                           "centre off the map",
                           "",
                           "empty footprint"};
  for (int code = 0; code < 10; ++code) {
    if (o.by_code[code] != 0) {
      out << ", " << o.by_code[code] << " " << names[code];
    }
  }
  out << ")";
  return out.str();
}

CycleResult DwaLocalPlanner::computeVelocityCommands(const Pose2D& pose, const Velocity2D& velocity) {
  CycleResult result;
  result.message = checkInputs(pose, velocity);
  if (!result.message.empty()) {
    return result;
  }
  const double radius = localWindowRadius(planner_.costmap());
  Plan local_plan = cropPlanToWindow(global_plan_, pose, radius);
  if (local_plan.empty()) {
    std::ostringstream out;
    out << "no pose of the global plan lies within " << radius << " m of the robot (the local window)";
    result.message = out.str();
    return result;
  }
  if (parameters().prune_plan) {
    pruned_count_ += prunePlan(pose, local_plan, global_plan_);
    if (local_plan.empty()) {
      result.message = "prune_plan erased every pose of the local plan (all are 1 m or more from the robot)";
      return result;
    }
  }
  planner_.updatePlanAndLocalCosts(pose, local_plan, footprint_);

  if (controller_.isPositionReached(pose, global_plan_.back(), parameters())) {
    result.mode = ControlMode::kStopRotate;
    const StopRotateCommand command = stopRotate(pose, velocity);
    result.stop_rotate_action = command.action;
    result.valid = command.ok;
    if (command.ok) {
      result.cmd = command.cmd;
      result.cost = 0.0;
    } else {
      result.message = std::string("goal position reached but the ") +
                       (command.action == StopRotateAction::kStopping ? "braking" : "rotate-in-place") +
                       " command is in collision";
    }
    return result;
  }

  const BestPath best = planner_.findBestPath(pose, velocity);
  result.cost = best.cost;
  result.local_plan = local_plan;
  if (!best.valid) {
    result.message = describeFailure(best);
    return result;
  }
  result.valid = true;
  result.cmd = best.cmd;
  result.trajectory = best.points;
  return result;
}

StopRotateCommand DwaLocalPlanner::stopRotate(const Pose2D& pose, const Velocity2D& velocity) {
  if (global_plan_.empty() || planner_.localPlan().empty() || planner_.costmap().empty()) {
    return StopRotateCommand{};
  }
  if (!planner_.criticsPrepared()) {
    planner_.prepareCritics();
  }
  DwaPlanner& planner = planner_;
  return controller_.computeVelocityCommands(
      pose, velocity, global_plan_.back(), parameters(), planner_.simPeriod(),
      [&planner](const Float3& p, const Float3& v, const Float3& sample) {
        return planner.checkTrajectory(p, v, sample);
      });
}

bool DwaLocalPlanner::isGoalReached(const Pose2D& pose, const Velocity2D& velocity) {
  if (global_plan_.empty() || !geometry::allFinite(pose.x, pose.y, pose.yaw) ||
      !geometry::allFinite(velocity.vx, velocity.vy, velocity.vth)) {
    return false;
  }
  return controller_.isGoalReached(pose, velocity, global_plan_.back(), parameters());
}

}  // namespace dwa
}  // namespace hybrid_local_planner
