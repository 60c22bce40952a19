#include "hybrid_local_planner/hybrid/sac_guard.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hybrid_local_planner {
namespace hybrid {
namespace {

double clampTo(double value, double lo, double hi) { return std::min(hi, std::max(lo, value)); }

}  // namespace

Velocity2D clampToLimits(double linear, double angular, const Velocity2D& current, const VelocityLimits& limits,
                         double period, bool& clamped) {
  double v = linear;
  double w = angular;
  if (std::isfinite(period) && period > 0.0) {
    v = clampTo(v, current.vx - limits.acc_lim_x * period, current.vx + limits.acc_lim_x * period);
    w = clampTo(w, current.vth - limits.acc_lim_theta * period, current.vth + limits.acc_lim_theta * period);
  }
  // The velocity limits come last: they hold even when the current velocity is already beyond them.
  if (limits.min_vel_x <= limits.max_vel_x) {
    v = clampTo(v, limits.min_vel_x, limits.max_vel_x);
  } else {
    // No speed meets both bounds: take the slowest one between them (never below min_vel_x's reverse limit
    // when max_vel_x is even lower, never above max_vel_x when min_vel_x is higher).
    v = clampTo(0.0, limits.max_vel_x, limits.min_vel_x);
  }
  v = clampTo(v, -limits.max_vel_trans, limits.max_vel_trans);
  w = clampTo(w, -limits.max_vel_theta, limits.max_vel_theta);
  clamped = std::fabs(v - linear) > 1e-12 || std::fabs(w - angular) > 1e-12;
  Velocity2D out;
  out.vx = v;
  out.vth = w;
  return out;
}

double rolloutCollisionTime(const CostmapView& costmap, const BlockingRule& rule, const Pose2D& pose,
                            const Velocity2D& command, double horizon) {
  unsigned int start_x = 0;
  unsigned int start_y = 0;
  if (costmap.empty() || !costmap.worldToMap(pose.x, pose.y, start_x, start_y) || !(horizon > 0.0)) {
    return -1.0;
  }
  const double v = command.vx;
  const double w = command.vth;
  double dt = horizon;
  if (std::fabs(v) > 1e-9) {
    dt = std::min(dt, 0.5 * costmap.resolution / std::fabs(v));
  }
  if (std::fabs(w) > 1e-9) {
    dt = std::min(dt, 0.1 / std::fabs(w));
  }
  const int steps = static_cast<int>(std::ceil(horizon / dt));
  dt = horizon / steps;
  double x = pose.x;
  double y = pose.y;
  double yaw = pose.yaw;
  for (int i = 1; i <= steps; ++i) {
    // Midpoint heading: exact for straight lines, second order on arcs.
    const double mid = yaw + 0.5 * w * dt;
    x += v * std::cos(mid) * dt;
    y += v * std::sin(mid) * dt;
    yaw += w * dt;
    unsigned int mx = 0;
    unsigned int my = 0;
    if (!costmap.worldToMap(x, y, mx, my)) {
      return -1.0;
    }
    if ((mx != start_x || my != start_y) && rule.blocks(costmap.getCost(mx, my))) {
      return i * dt;
    }
  }
  return -1.0;
}

GuardResult guardSacCommand(double linear, double angular, const Velocity2D& current, const Pose2D& pose,
                            const CostmapView& costmap, const BlockingRule& rule, const VelocityLimits& limits,
                            double period, const GuardOptions& options, bool dwa_valid,
                            const Velocity2D& dwa_command) {
  GuardResult result;
  result.command = clampToLimits(linear, angular, current, limits, period, result.clamped);
  std::ostringstream reason;
  if (result.clamped) {
    reason << "SAC command (" << linear << ", " << angular << ") clamped to the limits: (" << result.command.vx
           << ", " << result.command.vth << ")";
  }
  if (options.rollout) {
    result.rollout_checked = true;
    const double t = rolloutCollisionTime(costmap, rule, pose, result.command, options.horizon);
    if (t >= 0.0) {
      result.replaced = true;
      result.collision_time = t;
      const bool use_dwa = options.replace_with_dwa && dwa_valid;
      if (result.clamped) {
        reason << "; ";
      }
      reason << "SAC command (" << result.command.vx << ", " << result.command.vth
             << ") enters a blocked cell after " << t << " s; replaced by "
             << (use_dwa ? "DWA's command" : "a stop");
      result.command = use_dwa ? dwa_command : Velocity2D{};
    }
  }
  result.reason = reason.str();
  return result;
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
