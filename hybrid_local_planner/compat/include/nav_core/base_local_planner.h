/**
 * @file base_local_planner.h
 * @brief nav_core::BaseLocalPlanner, the noetic local-planner plugin interface.
 *
 * Part of the compatibility subset used only where the real nav_core package is absent.
 * The interface matches noetic's: four pure virtual methods, a protected default constructor.
 */
#ifndef NAV_CORE_BASE_LOCAL_PLANNER_H
#define NAV_CORE_BASE_LOCAL_PLANNER_H

#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <tf2_ros/buffer.h>

namespace nav_core
{
/**
 * @brief Interface every local planner loaded by move_base (or the harness) implements.
 */
class BaseLocalPlanner
{
public:
  /**
   * @brief Compute the velocity to send to the base for this control cycle.
   * @param cmd_vel Filled with the command on success.
   * @return true if a valid command was produced.
   */
  virtual bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) = 0;

  /** @brief Whether the goal pose of the current plan has been reached. */
  virtual bool isGoalReached() = 0;

  /**
   * @brief Hand the planner a new global plan.
   * @param plan The plan, in its own frame (usually the global planner's).
   * @return true if the plan was accepted.
   */
  virtual bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) = 0;

  /**
   * @brief Called once after construction.
   * @param name The planner's name; its parameters live under ~/name.
   * @param tf The transform buffer shared with the caller.
   * @param costmap_ros The local costmap.
   */
  virtual void initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros) = 0;

  virtual ~BaseLocalPlanner() {}

protected:
  BaseLocalPlanner() {}
};
}  // namespace nav_core

#endif  // NAV_CORE_BASE_LOCAL_PLANNER_H
