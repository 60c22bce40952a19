/**
 * @file nav_core_classical_planner.h
 * @brief Another nav_core local planner, loaded by its pluginlib name, as the hybrid's classical side.
 *
 * Set `~/<name>/classical_planner` (e.g. "dwa_local_planner/DWAPlannerROS") and HybridPlannerROS
 * runs that planner instead of our DWA core, initialised as "<name>/<its class name>" (its
 * parameters under ~/<name>/<class name>/, e.g. ~/HybridPlannerROS/DWAPlannerROS/). What the
 * cycle needs from it:
 * - the plan: it gets move_base's plan as is (its own frame) on every setPlan;
 * - its command and validity: computeVelocityCommands each cycle (it reads the costmap, tf
 *   and odometry itself: the core's costmap and pose are not passed on), and isGoalReached;
 * - the goal handling: the wrapped planner's final approach is taken to start when the robot is
 *   within xy_goal_tolerance (read from ~/<name>/) of the plan's end; from there it drives;
 * - the limits the SAC guard clamps to, and the control period: from the DWA parameters under
 *   ~/<name>/ (DWAPlanner.cfg's names and defaults) and controller_frequency, as for our DWA.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_NAV_CORE_CLASSICAL_PLANNER_H
#define HYBRID_LOCAL_PLANNER_ROS_NAV_CORE_CLASSICAL_PLANNER_H

#include <memory>
#include <string>
#include <vector>

#include <boost/shared_ptr.hpp>
#include <costmap_2d/costmap_2d_ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_core/base_local_planner.h>
#include <pluginlib/class_loader.hpp>
#include <tf2_ros/buffer.h>

#include "hybrid_local_planner/hybrid/classical_planner.h"

namespace hybrid_local_planner
{
/** @brief A pluginlib nav_core::BaseLocalPlanner behind the core's ClassicalPlanner interface. */
class NavCoreClassicalPlanner : public hybrid::ClassicalPlanner
{
public:
  /**
   * @brief Load and initialise `lookup_name`.
   * @param owner_name The hybrid plugin's name (the wrapped one is initialised as owner/<class name>).
   * @param limits SAC guard limits; @param period control period (s); @param xy_goal_tolerance (m).
   * @throws pluginlib::PluginlibException when the plugin is unknown or cannot be created.
   */
  NavCoreClassicalPlanner(const std::string& lookup_name, const std::string& owner_name, tf2_ros::Buffer* tf,
                          costmap_2d::Costmap2DROS* costmap_ros, const hybrid::VelocityLimits& limits, double period,
                          double xy_goal_tolerance);
  ~NavCoreClassicalPlanner() override;

  /** @brief Hand move_base's plan (its own frame) to the wrapped planner. */
  bool setRosPlan(const std::vector<geometry_msgs::PoseStamped>& plan);

  void setPlan(const Plan& plan) override;
  void updatePlan(const Plan& plan) override;
  void setCostmap(const CostmapView& costmap) override;
  void setFootprint(const Footprint& footprint) override;
  hybrid::ClassicalCommand computeCommand(const Pose2D& pose, const Velocity2D& velocity) override;
  bool isGoalReached(const Pose2D& pose, const Velocity2D& velocity) override;
  hybrid::VelocityLimits velocityLimits() const override;
  double controlPeriod() const override;

  /** @brief The pluginlib lookup name. */
  const std::string& lookupName() const
  {
    return lookup_name_;
  }

  /** @brief Update the limits, period and goal tolerance (the DWA parameters changed). */
  void setLimits(const hybrid::VelocityLimits& limits, double period, double xy_goal_tolerance);

private:
  std::string lookup_name_;
  std::unique_ptr<pluginlib::ClassLoader<nav_core::BaseLocalPlanner>> loader_;
  boost::shared_ptr<nav_core::BaseLocalPlanner> planner_;
  hybrid::VelocityLimits limits_;
  double period_;
  double xy_goal_tolerance_;
  Plan plan_;  ///< costmap frame, for the goal distance
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_NAV_CORE_CLASSICAL_PLANNER_H
