#include "hybrid_local_planner/ros/dwa_planner_ros.h"

#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/String.h>

#include "hybrid_local_planner/ros/ros_conversions.h"

PLUGINLIB_EXPORT_CLASS(hybrid_local_planner::DWAPlannerROS, nav_core::BaseLocalPlanner)

namespace hybrid_local_planner
{
namespace
{
const double kThrottle = 2.0;
}

DWAPlannerROS::DWAPlannerROS()
  : initialized_(false), tf_(nullptr), costmap_ros_(nullptr), have_default_config_(false)
{
}

DWAPlannerROS::~DWAPlannerROS() = default;

void DWAPlannerROS::initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros)
{
  if (initialized_)
  {
    ROS_WARN("DWAPlannerROS %s is already initialised; ignoring the second initialize()", name_.c_str());
    return;
  }
  name_ = name;
  tf_ = tf;
  costmap_ros_ = costmap_ros;
  ros::NodeHandle planner_nh("~/" + name);
  ros::NodeHandle root_nh("~");
  plan_publisher_.reset(new PlanPublisher(planner_nh));

  private_params_ = readPrivateParameters(planner_nh, root_nh);
  for (const auto& warning : core_.setSimPeriod(private_params_.sim_period))
    ROS_WARN("DWAPlannerROS: %s", warning.c_str());
  inputs_.reset(new LocalPlannerInputs(tf_, costmap_ros_, private_params_.odom_topic));
  std::vector<std::string> warnings = renamedParameters(planner_nh);
  const std::vector<std::string> out_of_range = outOfRangeParameters(planner_nh);
  warnings.insert(warnings.end(), out_of_range.begin(), out_of_range.end());
  std_msgs::String report;
  for (const auto& message : warnings)
  {
    ROS_WARN("DWAPlannerROS: %s", message.c_str());
    report.data += message + "\n";
  }
  parameter_warnings_pub_ = planner_nh.advertise<std_msgs::String>("parameter_warnings", 1, true);
  parameter_warnings_pub_.publish(report);

  reconfigure_server_.reset(new dynamic_reconfigure::Server<DWAPlannerConfig>(planner_nh));
  reconfigure_server_->setCallback(
      [this](DWAPlannerConfig& config, uint32_t level) { reconfigure(config, level); });
  initialized_ = true;
  ROS_INFO("DWAPlannerROS %s: control period %.3f s, odometry from %s", name_.c_str(), core_.simPeriod(),
           inputs_->odometry().topic().c_str());
}

void DWAPlannerROS::reconfigure(DWAPlannerConfig& config, uint32_t /*level*/)
{
  if (!have_default_config_)
  {
    default_config_ = config;
    have_default_config_ = true;
  }
  if (config.restore_defaults)
  {
    config = default_config_;
    config.restore_defaults = false;
  }
  std::lock_guard<std::mutex> lock(core_mutex_);
  for (const auto& warning : core_.setParameters(toDwaParameters(config, private_params_)))
    ROS_WARN("DWAPlannerROS %s: %s", name_.c_str(), warning.c_str());
}

bool DWAPlannerROS::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan)
{
  if (!initialized_)
  {
    ROS_ERROR("DWAPlannerROS: setPlan() called before initialize()");
    return false;
  }
  std::lock_guard<std::mutex> lock(core_mutex_);
  std::string error;
  // The core needs the plan in the costmap frame; each cycle re-expresses it.
  core_.setPlan(inputs_->setPlan(plan, error));
  return true;
}

std::string DWAPlannerROS::prepareCycle(CycleInputs& inputs)
{
  const std::string error = inputs_->read(inputs);
  if (!error.empty())
    return error;
  core_.updateGlobalPlan(inputs.plan);
  core_.setCostmap(inputs.costmap);
  core_.setFootprint(inputs.footprint);
  return "";
}

bool DWAPlannerROS::computeVelocityCommands(geometry_msgs::Twist& cmd_vel)
{
  cmd_vel = geometry_msgs::Twist();
  if (!initialized_)
  {
    ROS_ERROR_THROTTLE(kThrottle, "DWAPlannerROS: computeVelocityCommands() called before initialize()");
    return false;
  }
  std::lock_guard<std::mutex> lock(core_mutex_);
  CycleInputs inputs;
  last_failure_ = prepareCycle(inputs);
  if (!last_failure_.empty())
  {
    ROS_ERROR_THROTTLE(kThrottle, "DWAPlannerROS: %s", last_failure_.c_str());
    return false;
  }
  if (!inputs.odometry_received)
    ROS_WARN_THROTTLE(5.0, "DWAPlannerROS: no odometry on %s yet; planning from zero velocity",
                      inputs_->odometry().topic().c_str());
  // prune_plan, when on, erases from the front of the core's plan; the core keeps track of it.
  const dwa::CycleResult result = core_.computeVelocityCommands(inputs.pose, inputs.velocity);

  const std::string frame = inputs_->globalFrame();
  if (result.mode == dwa::ControlMode::kStopRotate)
    plan_publisher_->publish({}, {}, frame);
  else if (result.valid)
    plan_publisher_->publish(result.local_plan, result.trajectory, frame);
  else
    plan_publisher_->publish(result.local_plan, {}, frame);

  if (!result.valid)
  {
    last_failure_ = result.message;
    ROS_WARN_THROTTLE(kThrottle, "DWAPlannerROS: %s", result.message.c_str());
    return false;
  }
  cmd_vel.linear.x = result.cmd.vx;
  cmd_vel.linear.y = result.cmd.vy;
  cmd_vel.angular.z = result.cmd.vth;
  return true;
}

bool DWAPlannerROS::isGoalReached()
{
  if (!initialized_)
  {
    ROS_ERROR_THROTTLE(kThrottle, "DWAPlannerROS: isGoalReached() called before initialize()");
    return false;
  }
  std::lock_guard<std::mutex> lock(core_mutex_);
  CycleInputs inputs;
  if (!prepareCycle(inputs).empty())
    return false;
  if (core_.isGoalReached(inputs.pose, inputs.velocity))
  {
    ROS_INFO_THROTTLE(kThrottle, "DWAPlannerROS: goal reached");
    return true;
  }
  return false;
}
}  // namespace hybrid_local_planner
