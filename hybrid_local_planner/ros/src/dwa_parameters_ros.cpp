#include "hybrid_local_planner/ros/dwa_parameters_ros.h"

#include <cmath>
#include <sstream>
#include <utility>

namespace hybrid_local_planner
{
DwaPrivateParameters readPrivateParameters(const ros::NodeHandle& planner_nh, const ros::NodeHandle& root_nh)
{
  DwaPrivateParameters p;
  planner_nh.param("sum_scores", p.sum_scores, p.sum_scores);
  planner_nh.param("cheat_factor", p.cheat_factor, p.cheat_factor);
  planner_nh.param("odom_topic", p.odom_topic, p.odom_topic);
  root_nh.param("latch_xy_goal_tolerance", p.latch_xy_goal_tolerance, p.latch_xy_goal_tolerance);
  std::string key;
  double frequency = 0.0;
  if (planner_nh.searchParam("controller_frequency", key) && planner_nh.getParam(key, frequency) &&
      std::isfinite(frequency) && frequency > 0.0)
    p.sim_period = 1.0 / frequency;
  return p;
}

dwa::DwaParameters toDwaParameters(const DWAPlannerConfig& c, const DwaPrivateParameters& extra)
{
  dwa::DwaParameters p;
  p.max_vel_trans = c.max_vel_trans;
  p.min_vel_trans = c.min_vel_trans;
  p.max_vel_x = c.max_vel_x;
  p.min_vel_x = c.min_vel_x;
  p.max_vel_y = c.max_vel_y;
  p.min_vel_y = c.min_vel_y;
  p.max_vel_theta = c.max_vel_theta;
  p.min_vel_theta = c.min_vel_theta;
  p.acc_lim_x = c.acc_lim_x;
  p.acc_lim_y = c.acc_lim_y;
  p.acc_lim_theta = c.acc_lim_theta;
  p.acc_lim_trans = c.acc_lim_trans;
  p.prune_plan = c.prune_plan;
  p.xy_goal_tolerance = c.xy_goal_tolerance;
  p.yaw_goal_tolerance = c.yaw_goal_tolerance;
  p.trans_stopped_vel = c.trans_stopped_vel;
  p.theta_stopped_vel = c.theta_stopped_vel;
  p.sim_time = c.sim_time;
  p.sim_granularity = c.sim_granularity;
  p.angular_sim_granularity = c.angular_sim_granularity;
  p.path_distance_bias = c.path_distance_bias;
  p.goal_distance_bias = c.goal_distance_bias;
  p.occdist_scale = c.occdist_scale;
  p.twirling_scale = c.twirling_scale;
  p.stop_time_buffer = c.stop_time_buffer;
  p.oscillation_reset_dist = c.oscillation_reset_dist;
  p.oscillation_reset_angle = c.oscillation_reset_angle;
  p.forward_point_distance = c.forward_point_distance;
  p.scaling_speed = c.scaling_speed;
  p.max_scaling_factor = c.max_scaling_factor;
  p.vx_samples = c.vx_samples;
  p.vy_samples = c.vy_samples;
  p.vth_samples = c.vth_samples;
  p.use_dwa = c.use_dwa;
  p.restore_defaults = false;  // handled by the dynamic_reconfigure callback
  p.sum_scores = extra.sum_scores;
  p.cheat_factor = extra.cheat_factor;
  p.latch_xy_goal_tolerance = extra.latch_xy_goal_tolerance;
  return p;
}

std::vector<std::string> outOfRangeParameters(const ros::NodeHandle& planner_nh)
{
  std::vector<std::string> messages;
  const DWAPlannerConfig& min = DWAPlannerConfig::__getMin__();
  const DWAPlannerConfig& max = DWAPlannerConfig::__getMax__();
  for (const auto& param : DWAPlannerConfig::__getParamDescriptions__())
  {
    if (param->type != "double" && param->type != "int")
      continue;
    double value = 0.0;
    if (param->type == "int")
    {
      int v = 0;
      if (!planner_nh.getParam(param->name, v))
        continue;
      value = v;
    }
    else if (!planner_nh.getParam(param->name, value))
    {
      continue;
    }
    DWAPlannerConfig low = min;
    DWAPlannerConfig high = max;
    boost::any low_value;
    boost::any high_value;
    param->getValue(low, low_value);
    param->getValue(high, high_value);
    const double lo = param->type == "int" ? boost::any_cast<int>(low_value) : boost::any_cast<double>(low_value);
    const double hi = param->type == "int" ? boost::any_cast<int>(high_value) : boost::any_cast<double>(high_value);
    if (value < lo || value > hi || std::isnan(value))
    {
      std::ostringstream out;
      out << planner_nh.resolveName(param->name) << " = " << value << " is outside its range [" << lo << ", " << hi
          << "]; it is clamped to " << (std::isnan(value) ? 0.0 : (value < lo ? lo : hi));
      messages.push_back(out.str());
    }
  }
  return messages;
}

std::vector<std::string> renamedParameters(const ros::NodeHandle& planner_nh)
{
  static const std::pair<const char*, const char*> kRenamed[] = {
    { "max_trans_vel", "max_vel_trans" }, { "min_trans_vel", "min_vel_trans" }, { "max_rot_vel", "max_vel_theta" },
    { "min_rot_vel", "min_vel_theta" },   { "acc_limit_trans", "acc_lim_trans" }, { "rot_stopped_vel", "theta_stopped_vel" },
  };
  std::vector<std::string> messages;
  for (const auto& names : kRenamed)
  {
    if (planner_nh.hasParam(names.first))
      messages.push_back(planner_nh.resolveName(names.first) + " is a deprecated name and is ignored; use " +
                         names.second);
  }
  return messages;
}
}  // namespace hybrid_local_planner
