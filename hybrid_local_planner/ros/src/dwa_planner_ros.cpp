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
  global_plan_pub_ = planner_nh.advertise<nav_msgs::Path>("global_plan", 1);
  local_plan_pub_ = planner_nh.advertise<nav_msgs::Path>("local_plan", 1);

  private_params_ = readPrivateParameters(planner_nh, root_nh);
  for (const auto& warning : core_.setSimPeriod(private_params_.sim_period))
    ROS_WARN("DWAPlannerROS: %s", warning.c_str());
  odometry_.reset(new OdometrySubscriber(private_params_.odom_topic));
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
           odometry_->topic().c_str());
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
  global_plan_ = plan;
  dwa::Plan transformed;
  std::string error;
  // The core needs the plan in the costmap frame; each cycle re-expresses it.
  if (!transformPlan(*tf_, plan, costmap_ros_->getGlobalFrameID(), transformed, error))
    transformed.clear();
  core_.setPlan(transformed);
  return true;
}

std::string DWAPlannerROS::prepareCycle(dwa::Pose2D& pose)
{
  geometry_msgs::PoseStamped robot;
  if (!costmap_ros_->getRobotPose(robot))
    return "could not get the robot pose from the local costmap";
  pose = toPose2D(robot);
  dwa::Plan transformed;
  std::string error;
  if (!transformPlan(*tf_, global_plan_, costmap_ros_->getGlobalFrameID(), transformed, error))
    return error;
  core_.updateGlobalPlan(transformed);
  core_.setCostmap(viewOf(*costmap_ros_->getCostmap()));
  core_.setFootprint(toFootprint(costmap_ros_->getRobotFootprint()));
  return "";
}

void DWAPlannerROS::publishPlans(const dwa::Plan& global, const std::vector<dwa::Float3>& local)
{
  const ros::Time now = ros::Time::now();
  const std::string& frame = costmap_ros_->getGlobalFrameID();
  global_plan_pub_.publish(toPath(global, frame, now));
  local_plan_pub_.publish(toPath(local, frame, now));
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
  dwa::Pose2D pose;
  last_failure_ = prepareCycle(pose);
  if (!last_failure_.empty())
  {
    ROS_ERROR_THROTTLE(kThrottle, "DWAPlannerROS: %s", last_failure_.c_str());
    return false;
  }
  if (!odometry_->received())
    ROS_WARN_THROTTLE(5.0, "DWAPlannerROS: no odometry on %s yet; planning from zero velocity",
                      odometry_->topic().c_str());
  const std::size_t plan_size_before = core_.globalPlan().size();
  const dwa::CycleResult result = core_.computeVelocityCommands(pose, odometry_->velocity());
  // prune_plan erases from the front of the stored plan: mirror it on the ROS plan.
  const std::size_t pruned = plan_size_before - core_.globalPlan().size();
  if (pruned > 0 && pruned <= global_plan_.size())
    global_plan_.erase(global_plan_.begin(), global_plan_.begin() + pruned);

  if (result.mode == dwa::ControlMode::kStopRotate)
    publishPlans({}, {});
  else if (result.valid)
    publishPlans(result.local_plan, result.trajectory);
  else
    publishPlans(result.local_plan, {});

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
  dwa::Pose2D pose;
  if (!prepareCycle(pose).empty())
    return false;
  if (core_.isGoalReached(pose, odometry_->velocity()))
  {
    ROS_INFO_THROTTLE(kThrottle, "DWAPlannerROS: goal reached");
    return true;
  }
  return false;
}
}  // namespace hybrid_local_planner
