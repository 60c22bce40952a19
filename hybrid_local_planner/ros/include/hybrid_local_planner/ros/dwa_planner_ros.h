/**
 * @file dwa_planner_ros.h
 * @brief hybrid_local_planner/DWAPlannerROS: the nav_core plugin of our DWA.
 *
 * A thin adapter over hybrid_local_planner::dwa::DwaLocalPlanner that behaves like ROS's
 * dwa_local_planner/DWAPlannerROS: same parameter names (under ~/<name>/, dynamic_reconfigure
 * with DWAPlanner.cfg's types, defaults and ranges), odometry from `odom` (or
 * ~/<name>/odom_topic), latch_xy_goal_tolerance read at the node's private root, and
 * ~/<name>/global_plan and ~/<name>/local_plan published as nav_msgs/Path. A user's DWA YAML
 * works by changing only the plugin name. Parameters that were out of range (and clamped) or
 * use a deprecated name are logged and listed, one per line, on the latched
 * ~/<name>/parameter_warnings (std_msgs/String; empty when there are none).
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_DWA_PLANNER_ROS_H
#define HYBRID_LOCAL_PLANNER_ROS_DWA_PLANNER_ROS_H

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <dynamic_reconfigure/server.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <hybrid_local_planner/DWAPlannerConfig.h>
#include <nav_core/base_local_planner.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "hybrid_local_planner/dwa/local_planner.h"
#include "hybrid_local_planner/ros/dwa_parameters_ros.h"
#include "hybrid_local_planner/ros/local_planner_inputs.h"

namespace hybrid_local_planner
{
/** @brief Our DWA as a move_base local planner. */
class DWAPlannerROS : public nav_core::BaseLocalPlanner
{
public:
  DWAPlannerROS();
  ~DWAPlannerROS() override;

  /** @copydoc nav_core::BaseLocalPlanner::initialize */
  void initialize(std::string name, tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros) override;

  /** @copydoc nav_core::BaseLocalPlanner::setPlan */
  bool setPlan(const std::vector<geometry_msgs::PoseStamped>& plan) override;

  /**
   * @brief One DWA cycle. On false cmd_vel is zero and the reason is logged (throttled).
   * The caller holds the costmap's lock, as move_base does.
   */
  bool computeVelocityCommands(geometry_msgs::Twist& cmd_vel) override;

  /** @copydoc nav_core::BaseLocalPlanner::isGoalReached */
  bool isGoalReached() override;

  /** @brief Whether initialize() has run. */
  bool isInitialized() const
  {
    return initialized_;
  }

  /** @brief Why the last cycle failed ("" after a valid one). */
  const std::string& lastFailure() const
  {
    return last_failure_;
  }

private:
  void reconfigure(DWAPlannerConfig& config, uint32_t level);
  /** Read the cycle's inputs and hand costmap, footprint and plan to the core; "" or the reason it failed. */
  std::string prepareCycle(CycleInputs& inputs);

  bool initialized_;
  std::string name_;
  tf2_ros::Buffer* tf_;
  costmap_2d::Costmap2DROS* costmap_ros_;
  ros::Publisher parameter_warnings_pub_;
  std::unique_ptr<LocalPlannerInputs> inputs_;
  std::unique_ptr<PlanPublisher> plan_publisher_;
  std::unique_ptr<dynamic_reconfigure::Server<DWAPlannerConfig>> reconfigure_server_;
  DWAPlannerConfig default_config_;
  bool have_default_config_;
  DwaPrivateParameters private_params_;

  std::mutex core_mutex_;
  dwa::DwaLocalPlanner core_;
  std::string last_failure_;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_DWA_PLANNER_ROS_H
