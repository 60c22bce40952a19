/**
 * @file local_planner_harness.h
 * @brief A move_base-like control loop for any nav_core::BaseLocalPlanner plugin.
 *
 * For machines without move_base: loads a local-planner plugin by its pluginlib name, owns the
 * local Costmap2DROS, takes the global plan from a nav_msgs/Path topic and runs the control
 * loop at controller_frequency, publishing cmd_vel every cycle (zero when it cannot plan).
 *
 * Parameters (private namespace, names as move_base's):
 * - base_local_planner (string, "hybrid_local_planner/DWAPlannerROS"): pluginlib lookup name.
 * - controller_frequency (double, 20.0 Hz): control loop rate; also read by the plugin.
 * - plan_topic (string, "plan"): nav_msgs/Path topic with the global plan (node namespace).
 * - input_wait (double, 0.0 s): wall seconds a cycle waits for the inputs of its own time before
 *   it runs: the robot's transform at the cycle's time, an odometry message on odom_topic stamped
 *   at or after it (once odometry arrives) and, with the bundled costmap, a grid stamped at or
 *   after it (once grids arrive), and then for the node's pending callbacks (the plugin's own
 *   odometry subscriber among them) to be dispatched. For a simulator that advances its clock only
 *   after each cycle's command (nav_sim's lock-step bridge), where a grid published before the
 *   clock tick can still be on its way when the cycle starts. 0: no wait (move_base's behaviour).
 * - odom_topic (string, "odom"): the odometry input_wait waits for (subscribed only with input_wait).
 * - local_costmap/...: parameters of the local Costmap2DROS.
 * - <plugin name>/...: the plugin's own parameters.
 *
 * Topics: publishes cmd_vel (geometry_msgs/Twist) and ~state (std_msgs/String, one line per
 * cycle: "idle: ...", "running", "goal_reached", "planner_failed: ..." or "error: ...").
 */
#ifndef HYBRID_LOCAL_PLANNER_ROS_LOCAL_PLANNER_HARNESS_H
#define HYBRID_LOCAL_PLANNER_ROS_LOCAL_PLANNER_HARNESS_H

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <boost/shared_ptr.hpp>
#include <costmap_2d/costmap_2d_ros.h>
#include <geometry_msgs/Twist.h>
#include <nav_core/base_local_planner.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <pluginlib/class_loader.hpp>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

namespace hybrid_local_planner
{
/** @brief The control loop of move_base, without global planning or recovery. */
class LocalPlannerHarness
{
public:
  /** @param tf Transform buffer filled by a listener the caller owns. */
  explicit LocalPlannerHarness(tf2_ros::Buffer& tf);
  ~LocalPlannerHarness();

  /** @brief The node's --help text: what it does, its parameters with their defaults, its topics. */
  static std::string usage();

  /** @brief Run control cycles at controller_frequency until ROS shuts down. */
  void run();

  /** @brief One control cycle; publishes and returns the command. */
  geometry_msgs::Twist controlCycle();

  /** @brief The state line of the last cycle. */
  std::string state() const;

  /** @brief Whether a plugin was loaded and initialised. */
  bool hasPlanner() const
  {
    return static_cast<bool>(planner_);
  }

private:
  /** Make the class loader and check that lookup_name is a known plugin (else sets load_error_). */
  bool findPlanner(const std::string& lookup_name);
  /** Create and initialise the plugin; needs the costmap. */
  void loadPlanner(const std::string& lookup_name);
  void planCallback(const nav_msgs::Path::ConstPtr& path);
  void odomCallback(const nav_msgs::Odometry::ConstPtr& odom);
  /** Validate and hand over a pending plan; returns "" or the reason it cannot be used yet. */
  std::string takePendingPlan();
  geometry_msgs::Twist finishCycle(const geometry_msgs::Twist& cmd, const std::string& state);
  geometry_msgs::Twist fail(const std::string& reason);
  /** Wait up to input_wait_ wall seconds for the inputs of the cycle at `now`; "" or what is still missing. */
  std::string awaitCycleInputs(const ros::Time& now) const;

  tf2_ros::Buffer& tf_;
  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  ros::Publisher cmd_vel_pub_;
  ros::Publisher state_pub_;
  ros::Subscriber plan_sub_;
  ros::Subscriber odom_sub_;
  double controller_frequency_;
  double input_wait_;
  /** Stamp of the newest odometry message (input_wait only; zero before the first). */
  ros::Time last_odom_stamp_;
  std::string planner_name_;
  std::string load_error_;
  std::unique_ptr<costmap_2d::Costmap2DROS> costmap_ros_;
  std::unique_ptr<pluginlib::ClassLoader<nav_core::BaseLocalPlanner>> loader_;
  boost::shared_ptr<nav_core::BaseLocalPlanner> planner_;

  mutable std::mutex plan_mutex_;
  bool plan_pending_;
  nav_msgs::Path pending_plan_;
  bool has_active_plan_;
  bool goal_reached_;
  std::string state_;
};
}  // namespace hybrid_local_planner

#endif  // HYBRID_LOCAL_PLANNER_ROS_LOCAL_PLANNER_HARNESS_H
