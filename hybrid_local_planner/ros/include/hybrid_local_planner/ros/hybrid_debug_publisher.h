/**
 * @file hybrid_debug_publisher.h
 * @brief Publishes what a hybrid cycle decided, under ~/<name>/.
 *
 * Topics (all in the local costmap's frame):
 * - mode (hybrid_local_planner/HybridMode): the whole decision, every cycle;
 * - waypoints (nav_msgs/Path): the cycle's waypoints;
 * - clearance_path (nav_msgs/Path): the traced path robot -> waypoints;
 * - blocked_point (geometry_msgs/PointStamped): the first blocking cell on it, on blocked cycles;
 * - sac_goal (geometry_msgs/PoseStamped): the waypoint given to SAC, when SAC was asked.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_HYBRID_DEBUG_PUBLISHER_H
#define HYBRID_LOCAL_PLANNER_ROS_HYBRID_DEBUG_PUBLISHER_H

#include <string>

#include <hybrid_local_planner/HybridMode.h>
#include <ros/ros.h>

#include "hybrid_local_planner/hybrid/hybrid_planner.h"

namespace hybrid_local_planner
{
/** @brief The HybridMode message of a decision (stamp and frame as given). */
HybridMode toModeMessage(const hybrid::HybridDecision& decision, const std::string& frame, const ros::Time& stamp);

/** @brief Advertises and fills the hybrid's debug topics. */
class HybridDebugPublisher
{
public:
  /** @param planner_nh The plugin's namespace, ~/<name>. */
  explicit HybridDebugPublisher(ros::NodeHandle& planner_nh);

  /** @brief Publish one cycle's decision. */
  void publish(const hybrid::HybridDecision& decision, const std::string& frame, const ros::Time& stamp);

private:
  ros::Publisher mode_pub_;
  ros::Publisher waypoints_pub_;
  ros::Publisher clearance_pub_;
  ros::Publisher blocked_point_pub_;
  ros::Publisher sac_goal_pub_;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_HYBRID_DEBUG_PUBLISHER_H
