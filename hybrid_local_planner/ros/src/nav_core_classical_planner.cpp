#include "hybrid_local_planner/ros/nav_core_classical_planner.h"

#include <cmath>

#include "hybrid_local_planner/ros/plugin_discovery.h"

namespace hybrid_local_planner
{
NavCoreClassicalPlanner::NavCoreClassicalPlanner(const std::string& lookup_name, const std::string& owner_name,
                                                 tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros,
                                                 const hybrid::VelocityLimits& limits, double period,
                                                 double xy_goal_tolerance)
  : lookup_name_(lookup_name), limits_(limits), period_(period), xy_goal_tolerance_(xy_goal_tolerance)
{
#ifdef HYBRID_LOCAL_PLANNER_COMPAT_NAV_CORE
  // No nav_core package here: collect the files packages export for it ourselves.
  loader_.reset(new pluginlib::ClassLoader<nav_core::BaseLocalPlanner>(
      "hybrid_local_planner", "nav_core::BaseLocalPlanner", "plugin", findExportedPluginFiles("nav_core")));
#else
  loader_.reset(new pluginlib::ClassLoader<nav_core::BaseLocalPlanner>("nav_core", "nav_core::BaseLocalPlanner"));
#endif
  planner_ = loader_->createInstance(lookup_name);
  planner_->initialize(owner_name + "/" + loader_->getName(lookup_name), tf, costmap_ros);
}

NavCoreClassicalPlanner::~NavCoreClassicalPlanner()
{
  // The instance's code lives in the loader's library: release it first.
  planner_.reset();
}

bool NavCoreClassicalPlanner::setRosPlan(const std::vector<geometry_msgs::PoseStamped>& plan)
{
  return planner_->setPlan(plan);
}

void NavCoreClassicalPlanner::setPlan(const Plan& plan)
{
  plan_ = plan;
}

void NavCoreClassicalPlanner::updatePlan(const Plan& plan)
{
  plan_ = plan;
}

void NavCoreClassicalPlanner::setCostmap(const CostmapView& /*costmap*/)
{
}

void NavCoreClassicalPlanner::setFootprint(const Footprint& /*footprint*/)
{
}

hybrid::ClassicalCommand NavCoreClassicalPlanner::computeCommand(const Pose2D& pose, const Velocity2D& /*velocity*/)
{
  hybrid::ClassicalCommand out;
  out.source = lookup_name_;
  out.goal_handling = !plan_.empty() && std::hypot(pose.x - plan_.back().x, pose.y - plan_.back().y) <= xy_goal_tolerance_;
  geometry_msgs::Twist twist;
  bool ok = false;
  try
  {
    ok = planner_->computeVelocityCommands(twist);
  }
  catch (const std::exception& ex)
  {
    out.message = lookup_name_ + " threw: " + ex.what();
    return out;
  }
  if (!ok || !std::isfinite(twist.linear.x) || !std::isfinite(twist.linear.y) || !std::isfinite(twist.angular.z))
  {
    out.message = lookup_name_ + (ok ? " gave a non-finite command" : " found no valid command");
    return out;
  }
  out.valid = true;
  out.cmd.vx = twist.linear.x;
  out.cmd.vy = twist.linear.y;
  out.cmd.vth = twist.angular.z;
  return out;
}

bool NavCoreClassicalPlanner::isGoalReached(const Pose2D& /*pose*/, const Velocity2D& /*velocity*/)
{
  return planner_->isGoalReached();
}

hybrid::VelocityLimits NavCoreClassicalPlanner::velocityLimits() const
{
  return limits_;
}

double NavCoreClassicalPlanner::controlPeriod() const
{
  return period_;
}

void NavCoreClassicalPlanner::setLimits(const hybrid::VelocityLimits& limits, double period, double xy_goal_tolerance)
{
  limits_ = limits;
  period_ = period;
  xy_goal_tolerance_ = xy_goal_tolerance;
}
}  // namespace hybrid_local_planner
