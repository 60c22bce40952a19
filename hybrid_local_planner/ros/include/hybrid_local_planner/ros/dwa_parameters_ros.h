/**
 * @file dwa_parameters_ros.h
 * @brief DWA parameters from ROS: dynamic_reconfigure values and the private parameters.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_DWA_PARAMETERS_ROS_H
#define HYBRID_LOCAL_PLANNER_ROS_DWA_PARAMETERS_ROS_H

#include <string>
#include <vector>

#include <hybrid_local_planner/DWAPlannerConfig.h>
#include <ros/node_handle.h>

#include "hybrid_local_planner/dwa/parameters.h"

namespace hybrid_local_planner
{
/**
 * @brief The non-reconfigurable parameters of DWAPlannerROS.
 */
struct DwaPrivateParameters
{
  /** Sum the obstacle cost over the trajectory instead of taking the maximum (~/<name>/sum_scores). */
  bool sum_scores = false;
  /** Alignment is off within forward_point_distance * sqrt(cheat_factor) of the plan end (~/<name>/cheat_factor). */
  double cheat_factor = 1.0;
  /** Keep the goal position reached once reached (read at the node's private root, as ROS does). */
  bool latch_xy_goal_tolerance = false;
  /** Odometry topic (~/<name>/odom_topic, default "odom"). */
  std::string odom_topic = "odom";
  /** 1 / controller_frequency found by searching up from ~/<name>, else 0.05 s. */
  double sim_period = 0.05;
};

/**
 * @brief Read the private parameters: planner_nh is ~/<name>, root_nh is ~.
 */
DwaPrivateParameters readPrivateParameters(const ros::NodeHandle& planner_nh, const ros::NodeHandle& root_nh);

/** @brief Core parameters from a dynamic_reconfigure config plus the private parameters. */
dwa::DwaParameters toDwaParameters(const DWAPlannerConfig& config, const DwaPrivateParameters& extra);

/**
 * @brief One message per parameter set on the parameter server outside its DWAPlanner.cfg range
 *        (the dynamic_reconfigure server clamps those silently).
 */
std::vector<std::string> outOfRangeParameters(const ros::NodeHandle& planner_nh);

/**
 * @brief One message per deprecated parameter name present (max_trans_vel, min_trans_vel,
 *        max_rot_vel, min_rot_vel, acc_limit_trans, rot_stopped_vel), naming its replacement.
 */
std::vector<std::string> renamedParameters(const ros::NodeHandle& planner_nh);
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_DWA_PARAMETERS_ROS_H
