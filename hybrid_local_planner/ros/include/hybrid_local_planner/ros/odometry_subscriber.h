/**
 * @file odometry_subscriber.h
 * @brief Keeps the newest robot velocity from a nav_msgs/Odometry topic.
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_ODOMETRY_SUBSCRIBER_H
#define HYBRID_LOCAL_PLANNER_ROS_ODOMETRY_SUBSCRIBER_H

#include <mutex>
#include <string>

#include <nav_msgs/Odometry.h>
#include <ros/ros.h>

#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner
{
/**
 * @brief Subscribes (through a global NodeHandle) to odometry and hands out its twist.
 *
 * Messages with a non-finite twist are dropped with a throttled error; until a good message
 * arrives the velocity reads as zero, as ROS's odometry helper does.
 */
class OdometrySubscriber
{
public:
  /** @param topic Odometry topic, resolved in the node's namespace. */
  explicit OdometrySubscriber(const std::string& topic = "odom");

  /** @brief Subscribe to another topic. */
  void setTopic(const std::string& topic);

  /** @brief The newest twist in the robot frame (zero before the first message). */
  Velocity2D velocity() const;

  /** @brief Whether a usable message has arrived. */
  bool received() const;

  /** @brief The resolved topic name. */
  std::string topic() const;

private:
  void callback(const nav_msgs::Odometry::ConstPtr& msg);

  ros::Subscriber sub_;
  mutable std::mutex mutex_;
  Velocity2D velocity_;
  bool received_ = false;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_ODOMETRY_SUBSCRIBER_H
