/**
 * @file local_planner_inputs.h
 * @brief The ROS glue every local planner plugin of the package needs: the cycle's inputs from
 *        the local costmap, tf and odometry, and the plan topics.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_LOCAL_PLANNER_INPUTS_H
#define HYBRID_LOCAL_PLANNER_ROS_LOCAL_PLANNER_INPUTS_H

#include <memory>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d_ros.h>
#include <geometry_msgs/PoseStamped.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/types.h"
#include "hybrid_local_planner/ros/odometry_subscriber.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner
{
/** @brief What one control cycle reads, in the costmap's global frame. */
struct CycleInputs
{
  /** @brief Robot pose from the local costmap. */
  Pose2D pose;
  /** @brief Newest odometry twist (zero before the first message). */
  Velocity2D velocity;
  /** @brief Whether odometry has arrived. */
  bool odometry_received = false;
  /** @brief The stored plan re-expressed in the costmap frame (whole, as given to setPlan). */
  Plan plan;
  /** @brief View of the costmap's cells, valid while the caller holds the costmap's lock. */
  CostmapView costmap;
  /** @brief Padded footprint in the robot frame. */
  Footprint footprint;
};

/**
 * @brief Keeps the plan as move_base gave it and reads each cycle's inputs: the robot pose and
 *        cells from the Costmap2DROS, the plan through tf, the velocity from odometry.
 */
class LocalPlannerInputs
{
public:
  /**
   * @param tf move_base's tf buffer (not owned)
   * @param costmap_ros the local costmap (not owned)
   * @param odom_topic odometry topic
   */
  LocalPlannerInputs(tf2_ros::Buffer* tf, costmap_2d::Costmap2DROS* costmap_ros, const std::string& odom_topic);

  /**
   * @brief Stores a new plan (in its own frame) and returns it in the costmap frame.
   * @param error filled with the reason when the transform is not available (then the result is empty)
   */
  Plan setPlan(const std::vector<geometry_msgs::PoseStamped>& plan, std::string& error);

  /** @brief Reads the cycle's inputs; "" on success, otherwise the reason. */
  std::string read(CycleInputs& inputs) const;

  /** @brief The costmap's global frame (the frame of every core quantity). */
  std::string globalFrame() const;

  /** @brief The odometry source. */
  const OdometrySubscriber& odometry() const
  {
    return *odometry_;
  }

private:
  tf2_ros::Buffer* tf_;
  costmap_2d::Costmap2DROS* costmap_ros_;
  std::unique_ptr<OdometrySubscriber> odometry_;
  std::vector<geometry_msgs::PoseStamped> plan_;
};

/** @brief Publishes ~/<name>/global_plan and ~/<name>/local_plan as nav_msgs/Path. */
class PlanPublisher
{
public:
  /** @param planner_nh the plugin's node handle (~/<name>) */
  explicit PlanPublisher(ros::NodeHandle& planner_nh);

  /** @brief Publishes the followed plan and the chosen trajectory in `frame`. */
  void publish(const Plan& global, const std::vector<dwa::Float3>& local, const std::string& frame);

private:
  ros::Publisher global_plan_pub_;
  ros::Publisher local_plan_pub_;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_LOCAL_PLANNER_INPUTS_H
