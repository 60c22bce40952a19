/**
 * @file ros_conversions.h
 * @brief Conversions between ROS messages and the core's plain structs.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_ROS_CONVERSIONS_H
#define HYBRID_LOCAL_PLANNER_ROS_ROS_CONVERSIONS_H

#include <string>
#include <vector>

#include <costmap_2d/costmap_2d.h>
#include <geometry_msgs/Point.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/types.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner
{
/** @brief A non-owning view of a Costmap2D's cells (valid while the grid is locked and unchanged). */
CostmapView viewOf(const costmap_2d::Costmap2D& costmap);

/** @brief (x, y, yaw) of a stamped pose. */
Pose2D toPose2D(const geometry_msgs::PoseStamped& pose);

/** @brief The footprint polygon as core points. */
Footprint toFootprint(const std::vector<geometry_msgs::Point>& footprint);

/**
 * @brief Express a plan in another frame, as base_local_planner's transformGlobalPlan looks the
 *        transform up: the newest transform, from the plan's frame at the first pose's stamp.
 * @param error Filled with the reason when the transform is not available.
 * @return false on a tf error (lookup, connectivity or extrapolation) or an empty plan.
 */
bool transformPlan(const tf2_ros::Buffer& tf, const std::vector<geometry_msgs::PoseStamped>& plan,
                   const std::string& target_frame, Plan& out, std::string& error);

/** @brief A nav_msgs/Path of plan poses in `frame`. */
nav_msgs::Path toPath(const Plan& plan, const std::string& frame, const ros::Time& stamp);

/** @brief A nav_msgs/Path of trajectory points (x, y, theta) in `frame`. */
nav_msgs::Path toPath(const std::vector<dwa::Float3>& points, const std::string& frame, const ros::Time& stamp);
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_ROS_CONVERSIONS_H
