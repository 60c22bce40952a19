/**
 * @file hybrid_parameters_ros.h
 * @brief The hybrid's own parameters from ROS: cfg/HybridPlanner.cfg values -> hybrid::HybridParameters.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_HYBRID_PARAMETERS_ROS_H
#define HYBRID_LOCAL_PLANNER_ROS_HYBRID_PARAMETERS_ROS_H

#include <string>
#include <vector>

#include <hybrid_local_planner/HybridPlannerConfig.h>
#include <ros/node_handle.h>

#include "hybrid_local_planner/hybrid/parameters.h"

namespace hybrid_local_planner
{
/**
 * @brief Core parameters of a dynamic_reconfigure config, validated by the core.
 * @param warnings Receives one message per value that was not usable as given (an unknown
 *        choice name, a value out of range) and what was used instead.
 */
hybrid::HybridParameters toHybridParameters(const HybridPlannerConfig& config, std::vector<std::string>& warnings);

/**
 * @brief One message per hybrid parameter set on the parameter server (under hybrid_nh) outside
 *        its range or, for a choice, not one of its names (the dynamic_reconfigure server clamps
 *        numbers silently and keeps unknown strings).
 */
std::vector<std::string> outOfRangeHybridParameters(const ros::NodeHandle& hybrid_nh);
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_HYBRID_PARAMETERS_ROS_H
