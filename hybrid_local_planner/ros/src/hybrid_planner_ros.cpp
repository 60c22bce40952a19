#include "hybrid_local_planner/ros/hybrid_planner_ros.h"

#include <algorithm>

#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/String.h>

#include "hybrid_local_planner/ros/hybrid_parameters_ros.h"

PLUGINLIB_EXPORT_CLASS(hybrid_local_planner::HybridPlannerROS, nav_core::BaseLocalPlanner)

namespace hybrid_local_planner
{
namespace
{
/** Seconds between two log lines of the same text. */
const double kThrottle = 2.0;

geometry_msgs::Twist toTwist(const Velocity2D& velocity)
{
  geometry_msgs::Twist twist;
  twist.linear.x = velocity.vx;
  twist.linear.y = velocity.vy;
  twist.angular.z = velocity.vth;
  return twist;
}
}  // namespace

HybridPlannerROS::HybridPlannerROS() : HybridPlannerROS("HybridPlannerROS", nullptr)
{
}

HybridPlannerROS::HybridPlannerROS(std::string label, const hybrid::PlannerMode* forced_mode)
  : label_(std::move(label))
  , has_forced_mode_(forced_mode != nullptr)
  , forced_mode_(forced_mode ? *forced_mode : hybrid::PlannerMode::kHybrid)
  , initialized_(false)
  , tf_(nullptr)
  , costmap_ros_(nullptr)
  , dwa_(nullptr)
  , wrapped_(nullptr)
  , last_driver_(hybrid::Driver::kStop)
{
}

HybridPlannerROS::~HybridPlannerROS()
{
  // The servers call back into this object: stop them first.
  hybrid_reconfigure_.reset();
  dwa_reconfigure_.reset();
}

void HybridPlannerROS::initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros)
{
  if (initialized_)
  {
    ROS_WARN("%s %s is already initialised; ignoring the second initialize()", label_.c_str(), name_.c_str());
    return;
  }
  name_ = name;
  tf_ = tf;
  costmap_ros_ = costmap_ros;
  ros::NodeHandle planner_nh("~/" + name);
  ros::NodeHandle hybrid_nh("~/" + name + "/hybrid");
  ros::NodeHandle root_nh("~");
  plan_publisher_.reset(new PlanPublisher(planner_nh));
  parameter_warnings_pub_ = planner_nh.advertise<std_msgs::String>("parameter_warnings", 1, true);
  debug_.reset(new HybridDebugPublisher(planner_nh));

  private_params_ = readPrivateParameters(planner_nh, root_nh);
  inputs_.reset(new LocalPlannerInputs(tf, costmap_ros, private_params_.odom_topic));
  startup_warnings_ = renamedParameters(planner_nh);
  for (const auto& warning : outOfRangeParameters(planner_nh))
    startup_warnings_.push_back(warning);
  for (const auto& warning : outOfRangeHybridParameters(hybrid_nh))
    startup_warnings_.push_back(warning);
  if (has_forced_mode_ && hybrid_nh.hasParam("mode"))
    startup_warnings_.push_back(hybrid_nh.resolveName("mode") + " is ignored: " + label_ + " always runs in mode '" +
                                hybrid::plannerModeName(forced_mode_) + "'");

  std::unique_ptr<hybrid::ClassicalPlanner> classical;
  std::string classical_name;
  planner_nh.param("classical_planner", classical_name, std::string());
  if (!classical_name.empty())
  {
    try
    {
      // Limits and goal tolerance come with the DWA parameters below (reconfigureDwa).
      std::unique_ptr<NavCoreClassicalPlanner> wrapped(new NavCoreClassicalPlanner(
          classical_name, name, tf, costmap_ros, hybrid::VelocityLimits(), private_params_.sim_period, 0.1));
      wrapped_ = wrapped.get();
      classical = std::move(wrapped);
    }
    catch (const pluginlib::PluginlibException& ex)
    {
      startup_warnings_.push_back("cannot load classical_planner '" + classical_name + "' (" + ex.what() +
                                  "); using our DWA instead");
    }
  }
  if (!classical)
  {
    std::unique_ptr<hybrid::DwaClassicalPlanner> dwa(new hybrid::DwaClassicalPlanner());
    dwa_ = dwa.get();
    for (const auto& warning : dwa_->dwa().setSimPeriod(private_params_.sim_period))
      startup_warnings_.push_back(warning);
    classical = std::move(dwa);
  }
  planner_.reset(new hybrid::HybridPlanner(std::move(classical)));
  std::string service;
  double reconnect_period = 0.5;
  hybrid_nh.param("sac_service", service, std::string("/sac_planner_service/sac_command"));
  hybrid_nh.param("sac_reconnect_period", reconnect_period, 0.5);
  sac_client_ = std::make_shared<SacServiceClient>(service, reconnect_period);
  planner_->setSacSource(sac_client_);

  dwa_reconfigure_.reset(new dynamic_reconfigure::Server<DWAPlannerConfig>(planner_nh));
  dwa_reconfigure_->setCallback(
      [this](DWAPlannerConfig& config, uint32_t level) { reconfigureDwa(config, level); });
  hybrid_reconfigure_.reset(new dynamic_reconfigure::Server<HybridPlannerConfig>(hybrid_nh));
  hybrid_reconfigure_->setCallback(
      [this](HybridPlannerConfig& config, uint32_t level) { reconfigureHybrid(config, level); });
  for (const auto& warning : startup_warnings_)
    ROS_WARN("%s: %s", label_.c_str(), warning.c_str());
  publishParameterWarnings();
  initialized_ = true;
  ROS_INFO("%s %s: mode %s, classical side %s, control period %.3f s, SAC from %s (timeout %.3f s), odometry "
           "from %s",
           label_.c_str(), name_.c_str(), hybrid::plannerModeName(planner_->parameters().mode),
           wrapped_ ? wrapped_->lookupName().c_str() : "our DWA", planner_->classical().controlPeriod(),
           sac_client_->serviceName().c_str(), planner_->parameters().sac_timeout, inputs_->odometry().topic().c_str());
}

void HybridPlannerROS::reconfigureDwa(DWAPlannerConfig& config, uint32_t /*level*/)
{
  if (!have_dwa_default_)
  {
    dwa_default_config_ = config;
    have_dwa_default_ = true;
  }
  if (config.restore_defaults)
  {
    config = dwa_default_config_;
    config.restore_defaults = false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const dwa::DwaParameters params = toDwaParameters(config, private_params_);
  if (dwa_)
  {
    dwa_warnings_ = dwa_->dwa().setParameters(params);
  }
  else
  {
    dwa_warnings_.clear();
    wrapped_->setLimits(hybrid::velocityLimitsOf(params), private_params_.sim_period, params.xy_goal_tolerance);
  }
  for (const auto& warning : dwa_warnings_)
    ROS_WARN("%s %s: %s", label_.c_str(), name_.c_str(), warning.c_str());
  if (initialized_)
    publishParameterWarnings();
}

void HybridPlannerROS::reconfigureHybrid(HybridPlannerConfig& config, uint32_t /*level*/)
{
  if (!have_hybrid_default_)
  {
    hybrid_default_config_ = config;
    have_hybrid_default_ = true;
  }
  if (config.restore_defaults)
  {
    config = hybrid_default_config_;
    config.restore_defaults = false;
  }
  std::vector<std::string> warnings;
  hybrid::HybridParameters params = toHybridParameters(config, warnings);
  if (has_forced_mode_)
  {
    params.mode = forced_mode_;
    config.mode = hybrid::plannerModeName(forced_mode_);
  }
  else
  {
    // An unknown name fell back to the default: show the value in use.
    config.mode = hybrid::plannerModeName(params.mode);
  }
  config.sac_goal_rule = hybrid::sacGoalRuleName(params.sac_goal_rule);
  config.guard_replacement = hybrid::guardReplacementName(params.guard_replacement);
  // A call unanswered for this long is cut (a hung or dying node): 1 s, or 4 timeouts when longer.
  sac_client_->setService(config.sac_service, config.sac_reconnect_period, std::max(1.0, 4.0 * params.sac_timeout));
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& warning : planner_->setParameters(params))
    warnings.push_back(warning);
  hybrid_warnings_ = warnings;
  for (const auto& warning : hybrid_warnings_)
    ROS_WARN("%s %s: %s", label_.c_str(), name_.c_str(), warning.c_str());
  if (initialized_)
    publishParameterWarnings();
}

void HybridPlannerROS::publishParameterWarnings()
{
  std_msgs::String report;
  for (const auto* list : { &startup_warnings_, &dwa_warnings_, &hybrid_warnings_ })
    for (const auto& warning : *list)
      report.data += warning + "\n";
  parameter_warnings_pub_.publish(report);
}

bool HybridPlannerROS::setPlan(const std::vector<geometry_msgs::PoseStamped>& plan)
{
  if (!initialized_)
  {
    ROS_ERROR("%s: setPlan() called before initialize()", label_.c_str());
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  std::string error;
  if (wrapped_ && !wrapped_->setRosPlan(plan))
    warnThrottled(wrapped_->lookupName() + " refused the plan");
  // The core needs the plan in the costmap frame; each cycle re-expresses it.
  planner_->setPlan(inputs_->setPlan(plan, error));
  has_plan_ = !plan.empty();
  if (!has_plan_)
    warnThrottled("received an empty plan: zero velocity until a plan with poses arrives");
  else if (!error.empty())
    warnThrottled("the new plan cannot be used yet: " + error);
  return true;
}

std::string HybridPlannerROS::prepareCycle(CycleInputs& inputs)
{
  if (!has_plan_)
    return "no plan: the last plan given was empty (or none was given yet)";
  const std::string error = inputs_->read(inputs);
  if (!error.empty())
    return error;
  planner_->updatePlan(inputs.plan);
  planner_->setCostmap(inputs.costmap);
  planner_->setFootprint(inputs.footprint);
  return "";
}

hybrid::HybridDecision HybridPlannerROS::failedDecision(const std::string& reason)
{
  hybrid::HybridDecision decision;
  decision.valid = false;
  decision.driver = hybrid::Driver::kStop;
  decision.reason = hybrid::ModeReason::kBadInput;
  decision.message = reason;
  decision.cycle = planner_->skipCycle();
  decision.mode = planner_->parameters().mode;
  decision.filter = planner_->filter().state();
  decision.fallback_count = planner_->fallbackCount();
  return decision;
}

void HybridPlannerROS::publishPlans(const hybrid::HybridDecision& decision)
{
  // DWA's topics, as DWAPlannerROS publishes them (a wrapped planner publishes its own).
  if (!dwa_)
    return;
  const dwa::CycleResult& result = dwa_->lastResult();
  const std::string frame = inputs_->globalFrame();
  if (decision.dwa.goal_handling)
    plan_publisher_->publish({}, {}, frame);
  else if (result.valid)
    plan_publisher_->publish(result.local_plan, result.trajectory, frame);
  else
    plan_publisher_->publish(result.local_plan, {}, frame);
}

void HybridPlannerROS::warnThrottled(const std::string& text)
{
  const ros::WallTime now = ros::WallTime::now();
  auto it = last_logged_.find(text);
  if (it != last_logged_.end() && (now - it->second).toSec() < kThrottle)
    return;
  if (last_logged_.size() > 256)
    last_logged_.clear();
  last_logged_[text] = now;
  ROS_WARN("%s: %s", label_.c_str(), text.c_str());
}

void HybridPlannerROS::logDecision(const hybrid::HybridDecision& decision)
{
  if (decision.driver != last_driver_)
  {
    const char* why = decision.message.empty() ? hybrid::modeReasonName(decision.reason) : decision.message.c_str();
    if (decision.driver == hybrid::Driver::kStop)
      ROS_INFO("%s: zero velocity (%s)", label_.c_str(), why);
    else
      ROS_INFO("%s: %s drives (%s)", label_.c_str(), hybrid::driverName(decision.driver), why);
    last_driver_ = decision.driver;
  }
  if (decision.sac.outage_started)
    ROS_WARN("%s: SAC answer unusable (%s: %s); DWA's command is used until SAC answers again (fallbacks are "
             "counted on ~/%s/mode)",
             label_.c_str(), hybrid::sacStatusName(decision.sac.status), decision.sac.message.c_str(), name_.c_str());
  if (decision.sac.outage_ended)
    ROS_INFO("%s: SAC answers again (%llu fallbacks so far)", label_.c_str(),
             static_cast<unsigned long long>(decision.fallback_count));
  if (!decision.valid)
    warnThrottled("stopping the robot: " + decision.message);
  else if (decision.reason == hybrid::ModeReason::kNoWaypoints || decision.reason == hybrid::ModeReason::kGuardReplaced)
    warnThrottled(decision.message);
  else if (decision.sac_goal.valid && decision.sac_goal.all_blocked && decision.sac.requested)
    warnThrottled("every waypoint is blocked: " + decision.sac_goal.reason);
}

bool HybridPlannerROS::computeVelocityCommands(geometry_msgs::Twist& cmd_vel)
{
  cmd_vel = geometry_msgs::Twist();
  if (!initialized_)
  {
    ROS_ERROR_THROTTLE(kThrottle, "%s: computeVelocityCommands() called before initialize()", label_.c_str());
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  const ros::Time stamp = ros::Time::now();
  CycleInputs inputs;
  const std::string problem = prepareCycle(inputs);
  hybrid::HybridDecision decision;
  if (!problem.empty())
  {
    decision = failedDecision(problem);
  }
  else
  {
    if (!inputs.odometry_received)
      warnThrottled("no odometry on " + inputs_->odometry().topic() + " yet; planning from zero velocity");
    decision = planner_->compute(inputs.pose, inputs.velocity, stamp.toSec());
    publishPlans(decision);
  }
  debug_->publish(decision, inputs_->globalFrame(), stamp);
  logDecision(decision);
  if (!decision.valid)
    return false;
  cmd_vel = toTwist(decision.command);
  return true;
}

bool HybridPlannerROS::isGoalReached()
{
  if (!initialized_)
  {
    ROS_ERROR_THROTTLE(kThrottle, "%s: isGoalReached() called before initialize()", label_.c_str());
    return false;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  CycleInputs inputs;
  if (!prepareCycle(inputs).empty())
    return false;
  if (planner_->isGoalReached(inputs.pose, inputs.velocity))
  {
    ROS_INFO_THROTTLE(kThrottle, "%s: goal reached", label_.c_str());
    return true;
  }
  return false;
}
}  // namespace hybrid_local_planner
