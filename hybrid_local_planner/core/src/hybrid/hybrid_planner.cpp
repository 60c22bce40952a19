#include "hybrid_local_planner/hybrid/hybrid_planner.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>
#include <stdexcept>

#include "hybrid_local_planner/geometry/angles.h"
#include "hybrid_local_planner/geometry/cycle_inputs.h"
#include "hybrid_local_planner/geometry/plan_utils.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

double secondsBetween(SacClock::time_point from, SacClock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

HybridPlanner::HybridPlanner(std::unique_ptr<ClassicalPlanner> classical, const HybridParameters& params)
    : classical_(std::move(classical)) {
  if (!classical_) {
    throw std::invalid_argument("HybridPlanner needs a classical planner");
  }
  setParameters(params);
}

std::vector<std::string> HybridPlanner::setParameters(HybridParameters params) {
  warnings_ = validateParameters(params);
  const double period = classical_->controlPeriod();
  if (params.mode != PlannerMode::kDwa && std::isfinite(period) && params.sac_timeout >= period) {
    std::ostringstream out;
    out << "sac_timeout " << params.sac_timeout << " s is not inside the control period " << period
        << " s: a cycle waiting for SAC lasts longer than the period";
    warnings_.push_back(out.str());
  }
  params_ = params;
  filter_.configure(params_.filter_window, params_.filter_threshold);
  watchdog_.configure(params_.progress_watchdog, params_.stuck_timeout, params_.progress_distance);
  watchdog_.reset();
  moving_guard_.reset();
  return warnings_;
}

void HybridPlanner::setCostmap(const CostmapView& costmap) {
  costmap_ = costmap;
  classical_->setCostmap(costmap);
}

void HybridPlanner::setFootprint(const Footprint& footprint) {
  footprint_ = footprint;
  classical_->setFootprint(footprint);
}

void HybridPlanner::resetSwitching() {
  filter_.reset();
  watchdog_.reset();
}

void HybridPlanner::setPlan(const Plan& plan) {
  bool same_goal = !plan_.empty() && !plan.empty();
  if (same_goal) {
    const PlanPose& before = plan_.back();
    const PlanPose& after = plan.back();
    same_goal = std::hypot(after.x - before.x, after.y - before.y) <= kGoalChangeDistance &&
                std::fabs(geometry::shortestAngularDistance(before.yaw, after.yaw)) <= kGoalChangeYaw;
  }
  if (same_goal) {
    watchdog_.notePlanChanged();
  } else {
    resetSwitching();
  }
  plan_ = plan;
  have_closest_hint_ = false;
  classical_->setPlan(plan);
}

void HybridPlanner::updatePlan(const Plan& plan) {
  plan_ = plan;
  classical_->updatePlan(plan);
}

bool HybridPlanner::isGoalReached(const Pose2D& pose, const Velocity2D& velocity) {
  return classical_->isGoalReached(pose, velocity);
}

std::string HybridPlanner::checkInputs(const Pose2D& pose, const Velocity2D& velocity) const {
  const std::string basic = geometry::checkCycleInputs(costmap_, pose, velocity);
  if (!basic.empty()) {
    return basic;
  }
  if (plan_.empty()) {
    return "the global plan is empty";
  }
  for (std::size_t i = 0; i < plan_.size(); ++i) {
    if (!geometry::allFinite(plan_[i].x, plan_[i].y, plan_[i].yaw)) {
      return "global plan pose " + std::to_string(i) + " is not finite";
    }
  }
  return "";
}

HybridDecision HybridPlanner::compute(const Pose2D& pose, const Velocity2D& velocity, double now) {
  cycle_start_ = SacClock::now();
  HybridDecision d;
  d.cycle = ++cycle_;
  d.time = now;
  d.mode = params_.mode;
  const std::string input_error = checkInputs(pose, velocity);
  if (!input_error.empty()) {
    d.reason = ModeReason::kBadInput;
    d.driver = Driver::kStop;
    d.message = input_error;
    d.filter = filter_.state();
    d.watchdog = watchdog_.state();
    d.fallback_count = fallback_count_;
    d.sac_failure_count = sac_failure_count_;
    return d;
  }
  const BlockingRule rule{static_cast<std::uint8_t>(params_.clearance_cost_threshold), params_.unknown_is_blocked};
  // The closest pose is searched forward from the last one, over the local window radius of arc; on a new plan
  // from its first pose inside the local window (the pose DWA's crop starts at).
  const double radius = geometry::localWindowRadius(costmap_);
  if (!have_closest_hint_) {
    closest_hint_ = 0;
    for (std::size_t i = 0; i < plan_.size(); ++i) {
      if (std::hypot(plan_[i].x - pose.x, plan_[i].y - pose.y) <= radius) {
        closest_hint_ = i;
        break;
      }
    }
  }
  d.waypoints = generateWaypoints(plan_, pose, costmap_, params_.num_waypoints, params_.waypoint_spacing,
                                  closest_hint_, radius);
  if (!d.waypoints.points.empty()) {
    closest_hint_ = d.waypoints.closest_index;
    have_closest_hint_ = true;
    d.verdict = checkClearance(costmap_, pose, d.waypoints, rule);
    d.sac_goal = chooseSacGoal(d.waypoints, d.verdict, costmap_, rule, params_.sac_goal_rule,
                               params_.sac_goal_approach_distance, params_.sac_goal_max_distance);
  }

  // The request goes out first, so that an asynchronous source works while the classical planner computes.
  const bool ask_sac = params_.mode != PlannerMode::kDwa && d.sac_goal.valid;
  SacClock::time_point submitted;
  if (ask_sac) {
    submitted = SacClock::now();
    askSac(pose, velocity, d);
  }
  d.dwa = classical_->computeCommand(pose, velocity);

  d.filter = d.verdict.checked ? filter_.push(d.verdict.blocked) : filter_.state();
  const bool counting = params_.mode == PlannerMode::kHybrid && !d.waypoints.points.empty() &&
                        !d.dwa.goal_handling && !d.filter.blocked;
  d.watchdog = watchdog_.update(now, d.waypoints.remaining_plan_length, counting);
  d.path_blocked = d.filter.blocked || d.watchdog.stuck;

  if (d.sac.requested && d.sac.status == SacStatus::kNotAsked) {
    awaitSac(velocity, pose, d);
    d.sac.latency_s = secondsBetween(submitted, SacClock::now());
  }
  if (d.sac.requested) {
    const bool usable = d.sac.status == SacStatus::kOk;
    if (!usable) {
      ++sac_failure_count_;
      d.sac.outage_started = sac_was_usable_;
    } else {
      d.sac.outage_ended = !sac_was_usable_;
    }
    sac_was_usable_ = usable;
  }
  choose(d);
  guardMovingObstacles(pose, velocity, now, d);
  d.fallback_count = fallback_count_;
  d.sac_failure_count = sac_failure_count_;
  return d;
}

void HybridPlanner::askSac(const Pose2D& pose, const Velocity2D& velocity, HybridDecision& d) {
  d.sac.requested = true;
  d.sac.request.costmap = costmap_;
  d.sac.request.pose = pose;
  d.sac.request.velocity = velocity;
  d.sac.request.goal_x = d.sac_goal.x;
  d.sac.request.goal_y = d.sac_goal.y;
  d.sac.request.sequence = d.cycle;
  if (!sac_source_) {
    d.sac.status = SacStatus::kUnavailable;
    d.sac.message = "no SAC source is connected";
    return;
  }
  try {
    sac_source_->submit(d.sac.request);
  } catch (const std::exception& e) {
    d.sac.status = SacStatus::kFailed;
    d.sac.message = std::string("SAC request failed: ") + e.what();
  } catch (...) {
    d.sac.status = SacStatus::kFailed;
    d.sac.message = "SAC request failed with an unknown error";
  }
}

void HybridPlanner::awaitSac(const Velocity2D& velocity, const Pose2D& pose, HybridDecision& d) {
  const auto timeout = std::chrono::duration_cast<SacClock::duration>(std::chrono::duration<double>(params_.sac_timeout));
  const SacClock::time_point deadline = cycle_start_ + timeout;
  const SacClock::time_point wait_start = SacClock::now();
  SacReply reply;
  try {
    reply = sac_source_->await(deadline);
  } catch (const std::exception& e) {
    reply = SacReply{};
    reply.status = SacStatus::kFailed;
    reply.message = std::string("SAC source failed: ") + e.what();
  } catch (...) {
    reply = SacReply{};
    reply.status = SacStatus::kFailed;
    reply.message = "SAC source failed with an unknown error";
  }
  const SacClock::time_point returned = SacClock::now();
  d.sac.wait_s = secondsBetween(wait_start, returned);
  d.sac.inference_time_s = reply.inference_time_s;
  d.sac.status = reply.status;
  d.sac.message = reply.message;
  if (reply.status == SacStatus::kNotAsked) {
    d.sac.status = SacStatus::kFailed;
    d.sac.message = "the SAC source answered 'not asked' to a request";
  }
  if (reply.status != SacStatus::kOk) {
    if (d.sac.message.empty()) {
      d.sac.message = std::string("SAC answer ") + sacStatusName(reply.status);
    }
    return;
  }
  d.sac.raw.vx = reply.linear;
  d.sac.raw.vth = reply.angular;
  if (!std::isfinite(reply.linear) || !std::isfinite(reply.angular)) {
    std::ostringstream out;
    out << "SAC answered a non-finite command: linear=" << reply.linear << " angular=" << reply.angular;
    d.sac.status = SacStatus::kNonFinite;
    d.sac.message = out.str();
    return;
  }
  if (returned > deadline) {
    std::ostringstream out;
    out << "SAC answered " << 1000.0 * secondsBetween(deadline, returned) << " ms after the deadline ("
        << 1000.0 * params_.sac_timeout << " ms into the cycle)";
    d.sac.status = SacStatus::kLate;
    d.sac.message = out.str();
    return;
  }
  GuardOptions options;
  options.rollout = params_.guard_rollout;
  options.horizon = params_.guard_horizon;
  options.replace_with_dwa = params_.guard_replacement == GuardReplacement::kDwa;
  const BlockingRule rule{static_cast<std::uint8_t>(params_.clearance_cost_threshold), params_.unknown_is_blocked};
  // The guard's DWA replacement is DWA's command of this cycle, which is known by now.
  d.sac.guard = guardSacCommand(reply.linear, reply.angular, velocity, pose, costmap_, rule, commandLimits(),
                                classical_->controlPeriod(), options, d.dwa.valid, d.dwa.cmd);
}

void HybridPlanner::choose(HybridDecision& d) {
  const bool sac_usable = d.sac.status == SacStatus::kOk;
  std::ostringstream why;
  bool wants_sac = false;
  ModeReason sac_reason = ModeReason::kForcedSac;
  if (d.dwa.goal_handling) {
    d.reason = ModeReason::kGoalHandling;
    why << "goal position reached: " << d.dwa.source << " drives";
  } else if (params_.mode == PlannerMode::kDwa) {
    d.reason = ModeReason::kForcedDwa;
    why << "mode dwa";
  } else if (d.waypoints.points.empty()) {
    d.reason = ModeReason::kNoWaypoints;
    why << "no waypoints (" << d.waypoints.message << ")";
    if (params_.mode == PlannerMode::kSac) {
      why << "; SAC has no goal";
      d.driver = Driver::kStop;
      d.valid = false;
      d.message = why.str();
      return;
    }
    why << "; DWA drives";
  } else if (params_.mode == PlannerMode::kSac) {
    wants_sac = true;
    sac_reason = ModeReason::kForcedSac;
    why << "mode sac";
  } else if (d.filter.blocked) {
    wants_sac = true;
    sac_reason = ModeReason::kPathBlocked;
    int blocked = 0;
    for (bool b : d.filter.history) {
      blocked += b ? 1 : 0;
    }
    why << "path blocked in " << blocked << " of the last " << d.filter.window << " checks";
  } else if (d.watchdog.stuck) {
    wants_sac = true;
    sac_reason = ModeReason::kStuck;
    why << "no progress along the plan for " << params_.stuck_timeout << " s";
  } else {
    d.reason = ModeReason::kPathClear;
    why << "path clear";
  }

  if (wants_sac) {
    if (sac_usable && !d.sac.guard.replaced) {
      d.reason = sac_reason;
      d.driver = Driver::kSac;
      d.valid = true;
      d.command = d.sac.guard.command;
      why << ": SAC drives";
      if (d.sac.guard.clamped) {
        why << " (" << d.sac.guard.reason << ")";
      }
      d.message = why.str();
      return;
    }
    d.fallback = true;
    ++fallback_count_;
    if (sac_usable) {
      // The guard replaced SAC's command: by DWA's or a stop, both deliberate commands.
      d.reason = ModeReason::kGuardReplaced;
      d.command = d.sac.guard.command;
      const bool by_dwa = params_.guard_replacement == GuardReplacement::kDwa && d.dwa.valid;
      d.driver = by_dwa ? Driver::kDwa : Driver::kStop;
      d.valid = true;
      why << ": " << d.sac.guard.reason;
      d.message = why.str();
      return;
    }
    d.reason = ModeReason::kSacFallback;
    why << ", but " << d.sac.message;
    if (params_.mode == PlannerMode::kSac) {
      why << ": stop (SAC alone has no fallback)";
      d.driver = Driver::kStop;
      d.valid = false;
      d.message = why.str();
      return;
    }
    why << ": DWA's command instead";
  }

  // DWA drives.
  if (d.dwa.valid) {
    d.driver = Driver::kDwa;
    d.valid = true;
    d.command = d.dwa.cmd;
    if (!wants_sac) {
      why << ": DWA drives";
    }
  } else {
    d.driver = Driver::kStop;
    d.valid = false;
    // No waypoints and a SAC fallback keep their reason, which says more; the others become "no command".
    if (d.reason != ModeReason::kSacFallback && d.reason != ModeReason::kNoWaypoints) {
      d.reason = ModeReason::kNoCommand;
    }
    why << "; DWA has no command: " << d.dwa.message;
  }
  d.message = why.str();
}

void HybridPlanner::guardMovingObstacles(const Pose2D& pose, const Velocity2D& velocity, double now,
                                         HybridDecision& d) {
  if (!params_.moving_guard) {
    return;
  }
  MovingGuardOptions o;
  o.enabled = true;
  o.history = params_.moving_guard_history;
  o.min_shift = params_.moving_guard_min_shift;
  o.sensing_range = params_.moving_guard_sensing_range;
  o.obstacle_speed = params_.moving_guard_obstacle_speed;
  o.anticipation = params_.moving_guard_anticipation;
  // Backing away keeps to the linear range of the hybrid's commands.
  const VelocityLimits limits = commandLimits();
  o.back_speed = std::min(params_.moving_guard_back_speed, -limits.min_vel_x);
  o.back_off = params_.moving_guard_back_off && o.back_speed > 0.0;
  o.advance = params_.moving_guard_advance;
  // A cycle without a command still keeps its costmap; only a planner's command is checked.
  d.moving_guard = moving_guard_.apply(d.command, velocity, pose, footprint_, costmap_, now,
                                       classical_->controlPeriod(), limits.acc_lim_x, o,
                                       d.valid);
  if (!d.moving_guard.replaced) {
    return;
  }
  d.driver = Driver::kMovingGuard;
  d.reason = ModeReason::kMovingObstacle;
  d.command = d.moving_guard.command;
  d.message += "; moving obstacle: " + d.moving_guard.reason;
}

VelocityLimits HybridPlanner::commandLimits() const {
  VelocityLimits limits = classical_->velocityLimits();
  limits.min_vel_x = std::min(limits.min_vel_x, params_.sac_min_vel_x);
  return limits;
}

const char* driverName(Driver driver) {
  switch (driver) {
    case Driver::kDwa:
      return "dwa";
    case Driver::kSac:
      return "sac";
    case Driver::kStop:
      return "stop";
    case Driver::kMovingGuard:
      return "moving_guard";
  }
  return "unknown";
}

const char* modeReasonName(ModeReason reason) {
  switch (reason) {
    case ModeReason::kPathClear:
      return "path_clear";
    case ModeReason::kPathBlocked:
      return "path_blocked";
    case ModeReason::kStuck:
      return "stuck";
    case ModeReason::kForcedDwa:
      return "forced_dwa";
    case ModeReason::kForcedSac:
      return "forced_sac";
    case ModeReason::kGoalHandling:
      return "goal_handling";
    case ModeReason::kSacFallback:
      return "sac_fallback";
    case ModeReason::kGuardReplaced:
      return "guard_replaced";
    case ModeReason::kNoWaypoints:
      return "no_waypoints";
    case ModeReason::kBadInput:
      return "bad_input";
    case ModeReason::kNoCommand:
      return "no_command";
    case ModeReason::kMovingObstacle:
      return "moving_obstacle";
  }
  return "unknown";
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
