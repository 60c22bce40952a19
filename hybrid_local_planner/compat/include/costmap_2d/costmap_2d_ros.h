/**
 * @file costmap_2d_ros.h
 * @brief costmap_2d::Costmap2DROS (compatibility subset).
 *
 * Owns a Costmap2D, gets the robot pose from tf and exposes the footprint and frames, as the
 * real class does. Instead of layer plugins it is fed whole grids: nav_msgs/OccupancyGrid
 * messages whose data bytes carry raw costmap_2d cost values (0..255 stored in int8).
 *
 * Parameters, under ~/<name>/:
 * - global_frame (string, "map"): frame of the grid; incoming grids in another frame are refused.
 * - robot_base_frame (string, "base_link"): the robot's frame.
 * - transform_tolerance (double, 0.3 s): a robot pose older than this is refused.
 * - footprint (string or list) / robot_radius (double, 0.46 m): the robot's shape.
 * - footprint_padding (double, 0.01 m): added to the footprint.
 * - rolling_window (bool, false): reported by getLayeredCostmap()->isRolling().
 * - costmap_topic (string, "costmap"): topic of the raw-cost grids, resolved in the node's namespace.
 * - costmap_timeout (double, 1.0 s): isCurrent() is false once the newest grid is older than this
 *   (0 disables the age check).
 */
#ifndef COSTMAP_2D_COSTMAP_2D_ROS_H_
#define COSTMAP_2D_COSTMAP_2D_ROS_H_

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

#include <costmap_2d/costmap_2d.h>
#include <costmap_2d/footprint.h>
#include <costmap_2d/layered_costmap.h>
#include <geometry_msgs/Polygon.h>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>

namespace costmap_2d
{
/** @brief A costmap with a ROS face: frames, footprint, robot pose, fed from a topic. */
class Costmap2DROS
{
public:
  /**
   * @param name Parameter namespace under the node's private namespace.
   * @param tf The transform buffer used for the robot pose.
   */
  Costmap2DROS(const std::string& name, tf2_ros::Buffer& tf);
  ~Costmap2DROS();

  /** @brief The grid. Lock getCostmap()->getMutex() while reading it. */
  Costmap2D* getCostmap() const
  {
    return layered_costmap_->getCostmap();
  }

  /** @brief The grid and footprint holder. */
  LayeredCostmap* getLayeredCostmap() const
  {
    return layered_costmap_;
  }

  /**
   * @brief The robot pose in the global frame.
   * @return false on a tf error or when the newest transform is older than transform_tolerance.
   */
  bool getRobotPose(geometry_msgs::PoseStamped& global_pose) const;

  /** @brief Frame of the grid. */
  const std::string& getGlobalFrameID() const
  {
    return global_frame_;
  }
  /** @brief Frame of the robot. */
  const std::string& getBaseFrameID() const
  {
    return robot_base_frame_;
  }
  /** @brief The padded footprint, robot frame. */
  const std::vector<geometry_msgs::Point>& getRobotFootprint() const
  {
    return padded_footprint_;
  }
  /** @brief The footprint before padding, robot frame. */
  const std::vector<geometry_msgs::Point>& getUnpaddedRobotFootprint() const
  {
    return unpadded_footprint_;
  }
  /** @brief The padded footprint as a polygon. */
  geometry_msgs::Polygon getRobotFootprintPolygon() const
  {
    return toPolygon(padded_footprint_);
  }
  /**
   * @brief The padded footprint placed at the current robot pose (empty if the pose is unknown).
   */
  void getOrientedFootprint(std::vector<geometry_msgs::Point>& oriented_footprint) const;

  /** @brief Whether a grid has been received and is younger than costmap_timeout. */
  bool isCurrent() const;

  /** @brief Start taking grids (the constructor already does). */
  void start();
  /** @brief Stop taking grids. */
  void stop();
  /** @brief Ignore incoming grids until resume(). */
  void pause();
  /** @brief Take grids again after pause(). */
  void resume();
  /** @brief Forget the grid: every cell NO_INFORMATION, not current. */
  void resetLayers();

  /** @brief The transform tolerance in seconds. */
  double getTransformTolerance() const
  {
    return transform_tolerance_;
  }
  /** @brief The name given at construction. */
  std::string getName() const
  {
    return name_;
  }
  /** @brief Topic the grids come from (resolved). */
  std::string getCostmapTopic() const
  {
    return costmap_sub_.getTopic();
  }
  /** @brief Why the last incoming grid was refused ("" if none was). */
  std::string getLastRejection() const;
  /** @brief Header stamp of the last grid taken (zero before the first); set once the grid is copied in. */
  ros::Time getLastGridStamp() const;

private:
  void costmapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);

  std::string name_;
  tf2_ros::Buffer& tf_;
  ros::NodeHandle private_nh_;
  ros::Subscriber costmap_sub_;
  std::string costmap_topic_;
  LayeredCostmap* layered_costmap_;
  std::string global_frame_;
  std::string robot_base_frame_;
  double transform_tolerance_;
  double costmap_timeout_;
  std::vector<geometry_msgs::Point> unpadded_footprint_;
  std::vector<geometry_msgs::Point> padded_footprint_;
  std::atomic<bool> paused_;
  std::atomic<bool> received_;
  ros::Time last_update_;
  ros::Time last_grid_stamp_;
  mutable std::mutex status_mutex_;
  std::string last_rejection_;
};
}  // namespace costmap_2d

#endif  // COSTMAP_2D_COSTMAP_2D_ROS_H_
