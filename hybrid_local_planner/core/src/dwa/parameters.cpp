#include "hybrid_local_planner/dwa/parameters.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace hybrid_local_planner {
namespace dwa {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Where a parameter lives inside DwaParameters.
struct ParameterSlot {
  ParameterDescriptor descriptor;
  double DwaParameters::*as_double;
  int DwaParameters::*as_int;
  bool DwaParameters::*as_bool;
};

ParameterSlot doubleSlot(const char* name, double lo, double hi, double DwaParameters::*member, const char* meaning) {
  return {{name, ParameterType::kDouble, lo, hi, meaning}, member, nullptr, nullptr};
}
ParameterSlot intSlot(const char* name, int DwaParameters::*member, const char* meaning) {
  return {{name, ParameterType::kInt, 1.0, static_cast<double>(INT_MAX), meaning}, nullptr, member, nullptr};
}
ParameterSlot boolSlot(const char* name, bool DwaParameters::*member, const char* meaning) {
  return {{name, ParameterType::kBool, 0.0, 1.0, meaning}, nullptr, nullptr, member};
}

const std::vector<ParameterSlot>& slots() {
  using P = DwaParameters;
  static const std::vector<ParameterSlot> table = {
      doubleSlot("max_vel_trans", 0, kInf, &P::max_vel_trans, "largest |(vx, vy)| of a sample; full-speed reference of footprint scaling (m/s)"),
      doubleSlot("min_vel_trans", 0, kInf, &P::min_vel_trans, "translational speed below which a slow-turning sample is rejected; oscillation \"not driving\" threshold (m/s)"),
      doubleSlot("max_vel_x", -kInf, kInf, &P::max_vel_x, "upper bound of the forward velocity window (m/s)"),
      doubleSlot("min_vel_x", -kInf, kInf, &P::min_vel_x, "lower bound of the forward velocity window; negative allows reversing (m/s)"),
      doubleSlot("max_vel_y", -kInf, kInf, &P::max_vel_y, "upper bound of the sideways velocity window; 0 for differential drive (m/s)"),
      doubleSlot("min_vel_y", -kInf, kInf, &P::min_vel_y, "lower bound of the sideways velocity window; 0 for differential drive (m/s)"),
      doubleSlot("max_vel_theta", 0, kInf, &P::max_vel_theta, "bound of |omega| of the angular window (rad/s)"),
      doubleSlot("min_vel_theta", 0, kInf, &P::min_vel_theta, "minimum rotation speed: rejection rule and rotate-to-goal (rad/s)"),
      doubleSlot("acc_lim_x", 0, 20, &P::acc_lim_x, "forward acceleration limit (m/s^2)"),
      doubleSlot("acc_lim_y", 0, 20, &P::acc_lim_y, "sideways acceleration limit (m/s^2)"),
      doubleSlot("acc_lim_theta", 0, 20, &P::acc_lim_theta, "angular acceleration limit (rad/s^2)"),
      doubleSlot("acc_lim_trans", 0, kInf, &P::acc_lim_trans, "translational acceleration limit; unused by DWA (m/s^2)"),
      boolSlot("prune_plan", &P::prune_plan, "erase plan poses from the front while they are 1 m or more from the robot"),
      doubleSlot("xy_goal_tolerance", -kInf, kInf, &P::xy_goal_tolerance, "goal position tolerance (m)"),
      doubleSlot("yaw_goal_tolerance", -kInf, kInf, &P::yaw_goal_tolerance, "goal heading tolerance (rad)"),
      doubleSlot("trans_stopped_vel", -kInf, kInf, &P::trans_stopped_vel, "|vx|, |vy| at or below this count as stopped (m/s)"),
      doubleSlot("theta_stopped_vel", -kInf, kInf, &P::theta_stopped_vel, "|omega| at or below this counts as stopped (rad/s)"),
      doubleSlot("sim_time", 0, kInf, &P::sim_time, "simulated horizon of each trajectory (s)"),
      doubleSlot("sim_granularity", 0, kInf, &P::sim_granularity, "translational distance per simulation step (m)"),
      doubleSlot("angular_sim_granularity", 0, kInf, &P::angular_sim_granularity, "angular distance per simulation step (rad)"),
      doubleSlot("path_distance_bias", 0, kInf, &P::path_distance_bias, "weight of the distance to the path (times resolution)"),
      doubleSlot("goal_distance_bias", 0, kInf, &P::goal_distance_bias, "weight of the distance to the local goal (times resolution)"),
      doubleSlot("occdist_scale", 0, kInf, &P::occdist_scale, "weight of the obstacle cost; 0 disables collision checking"),
      doubleSlot("twirling_scale", 0, kInf, &P::twirling_scale, "weight of |omega| of the sample"),
      doubleSlot("stop_time_buffer", 0, kInf, &P::stop_time_buffer, "unused by DWA (s)"),
      doubleSlot("oscillation_reset_dist", 0, kInf, &P::oscillation_reset_dist, "travel that resets the oscillation flags (m)"),
      doubleSlot("oscillation_reset_angle", 0, kInf, &P::oscillation_reset_angle, "rotation that resets the oscillation flags (rad)"),
      doubleSlot("forward_point_distance", -kInf, kInf, &P::forward_point_distance, "distance of the nose point ahead of the robot (m)"),
      doubleSlot("scaling_speed", 0, kInf, &P::scaling_speed, "speed above which the footprint is scaled up (m/s)"),
      doubleSlot("max_scaling_factor", 0, kInf, &P::max_scaling_factor, "footprint growth at max_vel_trans"),
      intSlot("vx_samples", &P::vx_samples, "number of forward velocity samples"),
      intSlot("vy_samples", &P::vy_samples, "number of sideways velocity samples"),
      intSlot("vth_samples", &P::vth_samples, "number of angular velocity samples"),
      boolSlot("use_dwa", &P::use_dwa, "window over one control period at constant velocity (true) or rollout over sim_time (false)"),
      boolSlot("restore_defaults", &P::restore_defaults, "replace every value by its default"),
      boolSlot("sum_scores", &P::sum_scores, "private: sum the obstacle cost over the points instead of the maximum"),
      doubleSlot("cheat_factor", -kInf, kInf, &P::cheat_factor, "private: alignment is off within forward_point_distance*sqrt(cheat_factor) of the plan end"),
      boolSlot("latch_xy_goal_tolerance", &P::latch_xy_goal_tolerance, "once the goal position is reached, keep it reached until the next plan"),
  };
  return table;
}

const ParameterSlot& slotFor(const std::string& name) {
  for (const ParameterSlot& slot : slots()) {
    if (name == slot.descriptor.name) {
      return slot;
    }
  }
  throw std::invalid_argument("unknown DWA parameter '" + name + "'");
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

const std::vector<ParameterDescriptor>& parameterDescriptors() {
  static const std::vector<ParameterDescriptor> descriptors = [] {
    std::vector<ParameterDescriptor> out;
    for (const ParameterSlot& slot : slots()) {
      out.push_back(slot.descriptor);
    }
    return out;
  }();
  return descriptors;
}

const ParameterDescriptor* findParameter(const std::string& name) {
  for (const ParameterDescriptor& descriptor : parameterDescriptors()) {
    if (name == descriptor.name) {
      return &descriptor;
    }
  }
  return nullptr;
}

double getParameter(const DwaParameters& params, const std::string& name) {
  const ParameterSlot& slot = slotFor(name);
  if (slot.as_double != nullptr) {
    return params.*slot.as_double;
  }
  if (slot.as_int != nullptr) {
    return params.*slot.as_int;
  }
  return (params.*slot.as_bool) ? 1.0 : 0.0;
}

void setParameter(DwaParameters& params, const std::string& name, double value) {
  const ParameterSlot& slot = slotFor(name);
  if (slot.as_double != nullptr) {
    params.*slot.as_double = value;
  } else if (slot.as_int != nullptr) {
    if (!std::isfinite(value) || value > INT_MAX || value < INT_MIN) {
      throw std::invalid_argument("DWA parameter '" + name + "' must be an integer, got " + formatNumber(value));
    }
    params.*slot.as_int = static_cast<int>(value);
  } else {
    params.*slot.as_bool = value != 0.0;
  }
}

std::vector<std::string> validateParameters(DwaParameters& params) {
  std::vector<std::string> warnings;
  const DwaParameters defaults;
  if (params.restore_defaults) {
    const bool keep_sum_scores = params.sum_scores;
    const double keep_cheat_factor = params.cheat_factor;
    const bool keep_latch = params.latch_xy_goal_tolerance;
    params = defaults;
    // The private parameters are not part of the reconfigurable set.
    params.sum_scores = keep_sum_scores;
    params.cheat_factor = keep_cheat_factor;
    params.latch_xy_goal_tolerance = keep_latch;
    warnings.push_back("restore_defaults is set: every reconfigurable DWA parameter was reset to its default");
  }
  for (const ParameterSlot& slot : slots()) {
    const ParameterDescriptor& d = slot.descriptor;
    if (slot.as_double != nullptr) {
      double& value = params.*slot.as_double;
      if (std::isnan(value)) {
        value = defaults.*slot.as_double;
        warnings.push_back(std::string("DWA parameter ") + d.name + " is NaN; using the default " +
                           formatNumber(value));
      } else if (value < d.min || value > d.max) {
        const double clamped = value < d.min ? d.min : d.max;
        warnings.push_back(std::string("DWA parameter ") + d.name + " = " + formatNumber(value) +
                           " is outside [" + formatNumber(d.min) + ", " + formatNumber(d.max) + "]; clamped to " +
                           formatNumber(clamped));
        value = clamped;
      }
    } else if (slot.as_int != nullptr) {
      int& value = params.*slot.as_int;
      if (value < d.min) {
        warnings.push_back(std::string("DWA parameter ") + d.name + " = " + std::to_string(value) +
                           " is below 1; clamped to 1");
        value = 1;
      }
    }
  }
  for (double DwaParameters::*granularity : {&DwaParameters::sim_granularity, &DwaParameters::angular_sim_granularity}) {
    if (params.*granularity == 0.0) {
      const char* name = granularity == &DwaParameters::sim_granularity ? "sim_granularity" : "angular_sim_granularity";
      params.*granularity = defaults.*granularity;
      warnings.push_back(std::string("DWA parameter ") + name + " = 0 gives no finite step count; using the default " +
                         formatNumber(params.*granularity));
    }
  }
  // Legal but very costly settings are kept, with a warning that says why planning will be slow.
  const double steps = std::max(params.max_vel_trans * params.sim_time / params.sim_granularity,
                                params.max_vel_theta * params.sim_time / params.angular_sim_granularity);
  if (steps > 10000.0) {
    warnings.push_back("DWA parameters give up to " + formatNumber(std::ceil(steps)) +
                       " simulation steps per trajectory (sim_time / sim_granularity); planning will be slow");
  }
  const double samples = static_cast<double>(params.vx_samples) * params.vy_samples * params.vth_samples;
  if (samples > 100000.0) {
    warnings.push_back("DWA parameters give " + formatNumber(samples) +
                       " velocity samples per cycle (vx_samples * vy_samples * vth_samples); planning will be slow");
  }
  return warnings;
}

}  // namespace dwa
}  // namespace hybrid_local_planner
