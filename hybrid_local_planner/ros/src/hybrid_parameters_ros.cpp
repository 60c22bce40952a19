#include "hybrid_local_planner/ros/hybrid_parameters_ros.h"

#include <cstdio>

namespace hybrid_local_planner
{
namespace
{
std::string choicesOf(const hybrid::ParameterDescriptor& descriptor)
{
  std::string list;
  for (const auto& choice : descriptor.choices)
    list += (list.empty() ? "" : ", ") + choice;
  return list;
}

/** Set the choice parameter `name` from its name; an unknown name keeps the default and warns. */
void setChoice(hybrid::HybridParameters& params, const std::string& name, const std::string& value,
               std::vector<std::string>& warnings)
{
  const hybrid::ParameterDescriptor* descriptor = hybrid::findParameter(name);
  if (!descriptor)
    return;
  const int index = hybrid::choiceIndex(*descriptor, value);
  if (index < 0)
  {
    warnings.push_back(name + " '" + value + "' is not one of " + choicesOf(*descriptor) + "; using '" +
                       hybrid::choiceName(params, name) + "'");
    return;
  }
  hybrid::setParameter(params, name, index);
}
}  // namespace

hybrid::HybridParameters toHybridParameters(const HybridPlannerConfig& config, std::vector<std::string>& warnings)
{
  hybrid::HybridParameters params;
  setChoice(params, "mode", config.mode, warnings);
  params.num_waypoints = config.num_waypoints;
  params.waypoint_spacing = config.waypoint_spacing;
  params.clearance_cost_threshold = config.clearance_cost_threshold;
  params.unknown_is_blocked = config.unknown_is_blocked;
  params.filter_window = config.filter_window;
  params.filter_threshold = config.filter_threshold;
  setChoice(params, "sac_goal_rule", config.sac_goal_rule, warnings);
  params.sac_goal_approach_distance = config.sac_goal_approach_distance;
  params.sac_goal_max_distance = config.sac_goal_max_distance;
  params.sac_timeout = config.sac_timeout;
  params.sac_min_vel_x = config.sac_min_vel_x;
  params.guard_rollout = config.guard_rollout;
  params.guard_horizon = config.guard_horizon;
  setChoice(params, "guard_replacement", config.guard_replacement, warnings);
  params.moving_guard = config.moving_guard;
  params.moving_guard_history = config.moving_guard_history;
  params.moving_guard_min_shift = config.moving_guard_min_shift;
  params.moving_guard_sensing_range = config.moving_guard_sensing_range;
  params.moving_guard_obstacle_speed = config.moving_guard_obstacle_speed;
  params.moving_guard_anticipation = config.moving_guard_anticipation;
  params.moving_guard_back_off = config.moving_guard_back_off;
  params.moving_guard_back_speed = config.moving_guard_back_speed;
  params.moving_guard_advance = config.moving_guard_advance;
  params.progress_watchdog = config.progress_watchdog;
  params.stuck_timeout = config.stuck_timeout;
  params.progress_distance = config.progress_distance;
  for (const auto& warning : hybrid::validateParameters(params))
    warnings.push_back(warning);
  return params;
}

std::vector<std::string> outOfRangeHybridParameters(const ros::NodeHandle& hybrid_nh)
{
  std::vector<std::string> messages;
  char text[256];
  for (const auto& descriptor : hybrid::parameterDescriptors())
  {
    if (!hybrid_nh.hasParam(descriptor.name))
      continue;
    const std::string key = hybrid_nh.resolveName(descriptor.name);
    if (descriptor.type == hybrid::ParameterType::kChoice)
    {
      std::string value;
      if (!hybrid_nh.getParam(descriptor.name, value))
        messages.push_back(key + " must be one of " + choicesOf(descriptor) + " (a string)");
      else if (hybrid::choiceIndex(descriptor, value) < 0)
        messages.push_back(key + " '" + value + "' is not one of " + choicesOf(descriptor));
      continue;
    }
    if (descriptor.type == hybrid::ParameterType::kBool)
      continue;
    double value = 0.0;
    int int_value = 0;
    if (descriptor.type == hybrid::ParameterType::kInt && hybrid_nh.getParam(descriptor.name, int_value))
      value = int_value;
    else if (!hybrid_nh.getParam(descriptor.name, value))
      continue;
    if (!(value >= descriptor.min && value <= descriptor.max))
    {
      std::snprintf(text, sizeof(text), "%s = %g is outside [%g, %g]; it is clamped", key.c_str(), value,
                    descriptor.min, descriptor.max);
      messages.push_back(text);
    }
  }
  return messages;
}
}  // namespace hybrid_local_planner
