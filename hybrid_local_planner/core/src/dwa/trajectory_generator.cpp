#include "hybrid_local_planner/dwa/trajectory_generator.h"

#include <algorithm>
#include <cmath>

#include "hybrid_local_planner/dwa/velocity_samples.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

constexpr double kSpeedEpsilon = 1e-4;

/// Moves `current` toward `target` by at most acc·dt per axis without overshooting (single-precision result).
Float3 accelerateToward(const Float3& target, const Float3& current, const Float3& acc, double dt) {
  Float3 out{};
  for (int i = 0; i < 3; ++i) {
    if (current[i] < target[i]) {
      out[i] = static_cast<float>(std::min(static_cast<double>(target[i]), current[i] + acc[i] * dt));
    } else {
      out[i] = static_cast<float>(std::max(static_cast<double>(target[i]), current[i] - acc[i] * dt));
    }
  }
  return out;
}

/// One explicit Euler step with the heading at the start of the step (single-precision pose), given that heading's
/// cos and sin; the sideways axis uses cos and sin of heading + π/2 computed as such.
Float3 integrate(const Float3& pose, const Float3& vel, double dt, double cos_heading, double sin_heading) {
  const double side_heading = M_PI_2 + static_cast<double>(pose[2]);
  const double side_x = vel[1] == 0.0f ? 0.0 : vel[1] * std::cos(side_heading);
  const double side_y = vel[1] == 0.0f ? 0.0 : vel[1] * std::sin(side_heading);
  Float3 out{};
  out[0] = static_cast<float>(pose[0] + (vel[0] * cos_heading + side_x) * dt);
  out[1] = static_cast<float>(pose[1] + (vel[0] * sin_heading + side_y) * dt);
  out[2] = static_cast<float>(pose[2] + vel[2] * dt);
  return out;
}

}  // namespace

void TrajectoryGenerator::initialise(const Float3& pose, const Float3& velocity, const Float3& goal,
                                     const DwaParameters& params, double sim_period) {
  pose_ = pose;
  velocity_ = velocity;
  params_ = params;
  acc_limits_ = {static_cast<float>(params.acc_lim_x), static_cast<float>(params.acc_lim_y),
                 static_cast<float>(params.acc_lim_theta)};
  samples_.clear();

  double max_vel_x = params.max_vel_x;
  double max_vel_y = params.max_vel_y;
  const double max_vel_th = params.max_vel_theta;
  const double min_vel_th = -max_vel_th;
  double horizon = sim_period;
  if (!params.use_dwa) {
    // Rollout mode never samples a speed that would overshoot the local goal within sim_time.
    const double dist = std::hypot(static_cast<double>(goal[0] - pose[0]), static_cast<double>(goal[1] - pose[1]));
    max_vel_x = std::max(std::min(max_vel_x, dist / params.sim_time), params.min_vel_x);
    max_vel_y = std::max(std::min(max_vel_y, dist / params.sim_time), params.min_vel_y);
    horizon = params.sim_time;
  }
  window_max_[0] = static_cast<float>(std::min(max_vel_x, velocity[0] + acc_limits_[0] * horizon));
  window_max_[1] = static_cast<float>(std::min(max_vel_y, velocity[1] + acc_limits_[1] * horizon));
  window_max_[2] = static_cast<float>(std::min(max_vel_th, velocity[2] + acc_limits_[2] * horizon));
  window_min_[0] = static_cast<float>(std::max(params.min_vel_x, velocity[0] - acc_limits_[0] * horizon));
  window_min_[1] = static_cast<float>(std::max(params.min_vel_y, velocity[1] - acc_limits_[1] * horizon));
  window_min_[2] = static_cast<float>(std::max(min_vel_th, velocity[2] - acc_limits_[2] * horizon));

  const std::vector<double> xs = sampleVelocityAxis(window_min_[0], window_max_[0], params.vx_samples);
  const std::vector<double> ys = sampleVelocityAxis(window_min_[1], window_max_[1], params.vy_samples);
  const std::vector<double> ths = sampleVelocityAxis(window_min_[2], window_max_[2], params.vth_samples);
  samples_.reserve(xs.size() * ys.size() * ths.size());
  for (double x : xs) {
    for (double y : ys) {
      for (double th : ths) {
        samples_.push_back({static_cast<float>(x), static_cast<float>(y), static_cast<float>(th)});
      }
    }
  }
}

int TrajectoryGenerator::stepCount(const Float3& sample) const {
  const double speed = std::hypot(static_cast<double>(sample[0]), static_cast<double>(sample[1]));
  const double distance_steps = speed * params_.sim_time / params_.sim_granularity;
  const double angle_steps = std::fabs(static_cast<double>(sample[2])) * params_.sim_time /
                             params_.angular_sim_granularity;
  const double steps = std::ceil(std::max(distance_steps, angle_steps));
  if (!(steps >= 1.0) || steps > kMaxSteps) {
    return 0;
  }
  return static_cast<int>(steps);
}

bool TrajectoryGenerator::generate(const Float3& sample, Trajectory& trajectory) const {
  trajectory.cost = -1.0;
  trajectory.points.clear();
  trajectory.cos_theta.clear();
  trajectory.sin_theta.clear();
  const double speed = std::hypot(static_cast<double>(sample[0]), static_cast<double>(sample[1]));
  const double turn = std::fabs(static_cast<double>(sample[2]));
  const bool too_slow_translation = params_.min_vel_trans >= 0 && speed + kSpeedEpsilon < params_.min_vel_trans;
  const bool too_slow_rotation = params_.min_vel_theta >= 0 && turn + kSpeedEpsilon < params_.min_vel_theta;
  if (too_slow_translation && too_slow_rotation) {
    return false;
  }
  if (params_.max_vel_trans >= 0 && speed - kSpeedEpsilon > params_.max_vel_trans) {
    return false;
  }
  const int steps = stepCount(sample);
  if (steps == 0) {
    return false;
  }
  const double dt = params_.sim_time / steps;
  trajectory.time_delta = dt;

  Float3 loop_velocity = sample;
  if (!params_.use_dwa) {
    loop_velocity = accelerateToward(sample, velocity_, acc_limits_, dt);
  }
  trajectory.xv = loop_velocity[0];
  trajectory.yv = loop_velocity[1];
  trajectory.thetav = loop_velocity[2];

  const std::size_t count = static_cast<std::size_t>(steps);
  trajectory.points.resize(count);
  trajectory.cos_theta.resize(count);
  trajectory.sin_theta.resize(count);
  Float3 pose = pose_;
  for (std::size_t i = 0; i < count; ++i) {
    trajectory.points[i] = pose;
    const double heading = pose[2];
    const double cos_heading = std::cos(heading);
    const double sin_heading = std::sin(heading);
    trajectory.cos_theta[i] = cos_heading;
    trajectory.sin_theta[i] = sin_heading;
    if (!params_.use_dwa) {
      loop_velocity = accelerateToward(sample, loop_velocity, acc_limits_, dt);
    }
    pose = integrate(pose, loop_velocity, dt, cos_heading, sin_heading);
  }
  return true;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
