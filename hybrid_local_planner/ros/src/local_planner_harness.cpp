#include "hybrid_local_planner/ros/local_planner_harness.h"

#include <cmath>
#include <sstream>

#include <ros/callback_queue.h>
#include <std_msgs/String.h>

#include "hybrid_local_planner/ros/plugin_discovery.h"

namespace hybrid_local_planner
{
namespace
{
const char* const kDefaultPlanner = "hybrid_local_planner/DWAPlannerROS";
const double kDefaultControllerFrequency = 20.0;
const double kErrorThrottle = 2.0;
}  // namespace

std::string LocalPlannerHarness::usage()
{
  std::ostringstream text;
  text << "usage: rosrun hybrid_local_planner local_planner_harness [_parameter:=value ...]\n\n"
       << "The control loop of move_base without global planning or recovery: loads a\n"
       << "nav_core::BaseLocalPlanner plugin, owns the local costmap, takes the global plan from a\n"
       << "topic and publishes cmd_vel every cycle (zero when it cannot plan).\n\n"
       << "private parameters:\n"
       << "  base_local_planner (string, default " << kDefaultPlanner << "): pluginlib name of the plugin\n"
       << "  controller_frequency (double, default " << kDefaultControllerFrequency << " Hz): control loop rate\n"
       << "  plan_topic (string, default plan): nav_msgs/Path topic of the global plan\n"
       << "  input_wait (double, default 0 s): wall seconds a cycle waits for its own time's robot transform,\n"
       << "    odometry and costmap grid (for a simulator that steps its clock after each command; 0: no wait)\n"
       << "  odom_topic (string, default odom): the odometry input_wait waits for\n"
       << "  local_costmap/...: parameters of the local costmap\n"
       << "  <plugin name>/...: the plugin's own parameters\n\n"
       << "topics: publishes cmd_vel (geometry_msgs/Twist) and ~state (std_msgs/String)\n";
  return text.str();
}

LocalPlannerHarness::LocalPlannerHarness(tf2_ros::Buffer& tf)
  : tf_(tf)
  , private_nh_("~")
  , controller_frequency_(kDefaultControllerFrequency)
  , input_wait_(0.0)
  , plan_pending_(false)
  , has_active_plan_(false)
  , goal_reached_(false)
  , state_("idle: starting")
{
  private_nh_.param("controller_frequency", controller_frequency_, kDefaultControllerFrequency);
  if (!std::isfinite(controller_frequency_) || controller_frequency_ <= 0.0)
  {
    ROS_WARN("controller_frequency must be > 0 (got %f); using %.1f Hz", controller_frequency_,
             kDefaultControllerFrequency);
    controller_frequency_ = kDefaultControllerFrequency;
    private_nh_.setParam("controller_frequency", controller_frequency_);
  }
  private_nh_.param("input_wait", input_wait_, 0.0);
  if (!std::isfinite(input_wait_) || input_wait_ < 0.0)
  {
    ROS_WARN("input_wait must be >= 0 s (got %f); not waiting", input_wait_);
    input_wait_ = 0.0;
    private_nh_.setParam("input_wait", input_wait_);
  }
  std::string plan_topic;
  private_nh_.param("plan_topic", plan_topic, std::string("plan"));
  std::string lookup_name;
  private_nh_.param("base_local_planner", lookup_name, std::string(kDefaultPlanner));

  cmd_vel_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 1);
  state_pub_ = private_nh_.advertise<std_msgs::String>("state", 1, true);
  // Check the plugin first: the real Costmap2DROS waits for tf in its constructor, and an
  // unknown plugin must still be reported every cycle.
  if (findPlanner(lookup_name))
  {
    costmap_ros_.reset(new costmap_2d::Costmap2DROS("local_costmap", tf_));
    loadPlanner(lookup_name);
  }
  plan_sub_ = nh_.subscribe(plan_topic, 1, &LocalPlannerHarness::planCallback, this);
  if (input_wait_ > 0.0)
  {
    std::string odom_topic;
    private_nh_.param("odom_topic", odom_topic, std::string("odom"));
    odom_sub_ = nh_.subscribe(odom_topic, 10, &LocalPlannerHarness::odomCallback, this);
  }
}

void LocalPlannerHarness::odomCallback(const nav_msgs::Odometry::ConstPtr& odom)
{
  std::lock_guard<std::mutex> lock(plan_mutex_);
  if (odom->header.stamp > last_odom_stamp_)
    last_odom_stamp_ = odom->header.stamp;
}

LocalPlannerHarness::~LocalPlannerHarness()
{
  plan_sub_.shutdown();
  planner_.reset();
  loader_.reset();
}

bool LocalPlannerHarness::findPlanner(const std::string& lookup_name)
{
  try
  {
#ifdef HYBRID_LOCAL_PLANNER_COMPAT_NAV_CORE
    // No nav_core package here: collect the files packages export for it ourselves.
    loader_.reset(new pluginlib::ClassLoader<nav_core::BaseLocalPlanner>(
        "hybrid_local_planner", "nav_core::BaseLocalPlanner", "plugin", findExportedPluginFiles("nav_core")));
#else
    loader_.reset(new pluginlib::ClassLoader<nav_core::BaseLocalPlanner>("nav_core", "nav_core::BaseLocalPlanner"));
#endif
  }
  catch (const pluginlib::PluginlibException& ex)
  {
    load_error_ = std::string("cannot list local planner plugins: ") + ex.what();
    ROS_ERROR("%s", load_error_.c_str());
    return false;
  }
  if (loader_->isClassAvailable(lookup_name))
    return true;
  std::string known;
  for (const auto& name : loader_->getDeclaredClasses())
    known += (known.empty() ? "" : ", ") + name;
  load_error_ = "unknown local planner plugin '" + lookup_name + "' (known: " + (known.empty() ? "none" : known) +
                "); set ~base_local_planner";
  ROS_ERROR("%s", load_error_.c_str());
  return false;
}

void LocalPlannerHarness::loadPlanner(const std::string& lookup_name)
{
  try
  {
    planner_ = loader_->createInstance(lookup_name);
    planner_name_ = loader_->getName(lookup_name);
    planner_->initialize(planner_name_, &tf_, costmap_ros_.get());
    ROS_INFO("Loaded local planner %s (parameters under %s/%s)", lookup_name.c_str(),
             private_nh_.getNamespace().c_str(), planner_name_.c_str());
  }
  catch (const pluginlib::PluginlibException& ex)
  {
    planner_.reset();
    load_error_ = "cannot load local planner plugin '" + lookup_name + "': " + ex.what();
    ROS_ERROR("%s", load_error_.c_str());
  }
}

void LocalPlannerHarness::planCallback(const nav_msgs::Path::ConstPtr& path)
{
  std::lock_guard<std::mutex> lock(plan_mutex_);
  pending_plan_ = *path;
  plan_pending_ = true;
}

std::string LocalPlannerHarness::takePendingPlan()
{
  nav_msgs::Path path;
  {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    if (!plan_pending_)
      return "";
    path = pending_plan_;
  }
  const auto drop_pending = [this]() {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    plan_pending_ = false;
  };
  if (path.poses.empty())
  {
    drop_pending();
    has_active_plan_ = false;
    return "received an empty plan: stopping until a new plan arrives";
  }
  std::vector<geometry_msgs::PoseStamped> poses = path.poses;
  for (auto& pose : poses)
  {
    if (pose.header.frame_id.empty())
      pose.header.frame_id = path.header.frame_id;
    if (!std::isfinite(pose.pose.position.x) || !std::isfinite(pose.pose.position.y) ||
        !std::isfinite(pose.pose.orientation.z) || !std::isfinite(pose.pose.orientation.w))
    {
      drop_pending();
      has_active_plan_ = false;
      return "received a plan with a non-finite pose: stopping until a new plan arrives";
    }
  }
  const std::string& frame = poses.front().header.frame_id;
  std::string tf_error;
  if (frame.empty() ||
      !tf_.canTransform(costmap_ros_->getGlobalFrameID(), frame, ros::Time(0), ros::Duration(0), &tf_error))
  {
    // Keep it pending: tf may still be coming up.
    has_active_plan_ = false;
    return "plan frame '" + frame + "' cannot be transformed to '" + costmap_ros_->getGlobalFrameID() +
           "'" + (tf_error.empty() ? "" : ": " + tf_error);
  }
  drop_pending();
  if (!planner_->setPlan(poses))
  {
    has_active_plan_ = false;
    return "the local planner refused the plan";
  }
  has_active_plan_ = true;
  goal_reached_ = false;
  return "";
}

geometry_msgs::Twist LocalPlannerHarness::finishCycle(const geometry_msgs::Twist& cmd, const std::string& state)
{
  cmd_vel_pub_.publish(cmd);
  {
    std::lock_guard<std::mutex> lock(plan_mutex_);
    state_ = state;
  }
  std_msgs::String msg;
  msg.data = state;
  state_pub_.publish(msg);
  return cmd;
}

geometry_msgs::Twist LocalPlannerHarness::fail(const std::string& reason)
{
  ROS_ERROR_THROTTLE(kErrorThrottle, "%s", reason.c_str());
  return finishCycle(geometry_msgs::Twist(), "error: " + reason);
}

std::string LocalPlannerHarness::awaitCycleInputs(const ros::Time& now) const
{
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(input_wait_);
  while (true)
  {
    std::string missing;
#ifdef HYBRID_LOCAL_PLANNER_COMPAT_NAV_CORE
    // Before the first grid there is nothing to wait for: the cycle reports the missing costmap.
    const ros::Time grid = costmap_ros_->getLastGridStamp();
    if (!grid.isZero() && grid < now)
      missing = "a grid stamped at the cycle's time on " + costmap_ros_->getCostmapTopic();
#endif
    if (missing.empty() && !tf_.canTransform(costmap_ros_->getGlobalFrameID(), costmap_ros_->getBaseFrameID(), now))
      missing = "the transform " + costmap_ros_->getGlobalFrameID() + " -> " + costmap_ros_->getBaseFrameID() +
                " at the cycle's time";
    if (missing.empty())
    {
      std::lock_guard<std::mutex> lock(plan_mutex_);
      if (!last_odom_stamp_.isZero() && last_odom_stamp_ < now)
        missing = "odometry stamped at the cycle's time on " + odom_sub_.getTopic();
    }
    // The plugin subscribes to the same messages: their callbacks must have been dispatched too.
    if (missing.empty() && !ros::getGlobalCallbackQueue()->isEmpty())
      missing = "the dispatch of the received messages";
    if (missing.empty() || ros::WallTime::now() >= deadline || !ros::ok())
      return missing;
    ros::WallDuration(0.001).sleep();
  }
}

geometry_msgs::Twist LocalPlannerHarness::controlCycle()
{
  if (!planner_)
    return fail(load_error_);
  if (input_wait_ > 0.0)
  {
    const ros::Time now = ros::Time::now();
    const std::string missing = awaitCycleInputs(now);
    if (!missing.empty())
      ROS_WARN_THROTTLE(kErrorThrottle, "cycle at t=%.3f s: no %s after waiting %.1f s (input_wait); running on "
                        "the newest inputs", now.toSec(), missing.c_str(), input_wait_);
  }
  if (!costmap_ros_->isCurrent())
  {
#ifdef HYBRID_LOCAL_PLANNER_COMPAT_NAV_CORE
    const std::string rejection = costmap_ros_->getLastRejection();
    return fail("no current costmap on " + costmap_ros_->getCostmapTopic() +
                (rejection.empty() ? "" : " (last grid refused: " + rejection + ")"));
#else
    return fail("the local costmap is not current (its sensors are late or silent)");
#endif
  }
  const std::string plan_problem = takePendingPlan();
  if (!plan_problem.empty())
    return fail(plan_problem);
  if (!has_active_plan_)
    return finishCycle(geometry_msgs::Twist(), "idle: waiting for a plan");
  if (goal_reached_)
    return finishCycle(geometry_msgs::Twist(), "goal_reached");

  geometry_msgs::Twist cmd;
  bool ok = false;
  {
    costmap_2d::Costmap2D::mutex_t::scoped_lock lock(*costmap_ros_->getCostmap()->getMutex());
    if (planner_->isGoalReached())
    {
      goal_reached_ = true;
      return finishCycle(geometry_msgs::Twist(), "goal_reached");
    }
    ok = planner_->computeVelocityCommands(cmd);
  }
  if (!ok)
  {
    ROS_WARN_THROTTLE(kErrorThrottle, "The local planner could not find a valid command; stopping the robot");
    return finishCycle(geometry_msgs::Twist(), "planner_failed: no valid command");
  }
  return finishCycle(cmd, "running");
}

void LocalPlannerHarness::run()
{
  ros::Rate rate(controller_frequency_);
  while (ros::ok())
  {
    controlCycle();
    if (!rate.sleep())
      ROS_WARN_THROTTLE(5.0, "Control loop missed its desired rate of %.1f Hz (cycle took %.4f s)",
                        controller_frequency_, rate.cycleTime().toSec());
  }
  cmd_vel_pub_.publish(geometry_msgs::Twist());
}

std::string LocalPlannerHarness::state() const
{
  std::lock_guard<std::mutex> lock(plan_mutex_);
  return state_;
}
}  // namespace hybrid_local_planner
