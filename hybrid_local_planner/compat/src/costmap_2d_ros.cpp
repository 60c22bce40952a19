#include <costmap_2d/costmap_2d_ros.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include <tf2/utils.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>

namespace costmap_2d
{
namespace
{
// OccupancyGrid carries the resolution as float32: 0.05 arrives as 0.0500000007. The grid's
// publisher meant the shortest decimal that rounds to that float, so read it back as that.
double decimalResolution(float resolution)
{
  char text[32];
  const auto written = std::to_chars(text, text + sizeof(text) - 1, resolution);
  if (written.ec != std::errc())
    return resolution;
  *written.ptr = '\0';
  return std::strtod(text, nullptr);
}
}  // namespace

Costmap2DROS::Costmap2DROS(const std::string& name, tf2_ros::Buffer& tf)
  : name_(name)
  , tf_(tf)
  , private_nh_("~/" + name)
  , layered_costmap_(nullptr)
  , transform_tolerance_(0.3)
  , costmap_timeout_(1.0)
  , paused_(false)
  , received_(false)
{
  private_nh_.param("global_frame", global_frame_, std::string("map"));
  private_nh_.param("robot_base_frame", robot_base_frame_, std::string("base_link"));
  private_nh_.param("transform_tolerance", transform_tolerance_, 0.3);
  private_nh_.param("costmap_timeout", costmap_timeout_, 1.0);
  private_nh_.param("costmap_topic", costmap_topic_, std::string("costmap"));
  bool rolling_window = false;
  private_nh_.param("rolling_window", rolling_window, false);
  double padding = 0.01;
  private_nh_.param("footprint_padding", padding, 0.01);

  layered_costmap_ = new LayeredCostmap(global_frame_, rolling_window);
  unpadded_footprint_ = makeFootprintFromParams(private_nh_);
  padded_footprint_ = unpadded_footprint_;
  padFootprint(padded_footprint_, padding);
  layered_costmap_->setFootprint(padded_footprint_);
  start();
}

Costmap2DROS::~Costmap2DROS()
{
  stop();
  delete layered_costmap_;
}

void Costmap2DROS::start()
{
  if (!costmap_sub_)
  {
    ros::NodeHandle nh;
    costmap_sub_ = nh.subscribe(costmap_topic_, 1, &Costmap2DROS::costmapCallback, this);
  }
  paused_ = false;
}

void Costmap2DROS::stop()
{
  costmap_sub_.shutdown();
}

void Costmap2DROS::pause()
{
  paused_ = true;
}

void Costmap2DROS::resume()
{
  paused_ = false;
}

void Costmap2DROS::resetLayers()
{
  Costmap2D* grid = getCostmap();
  Costmap2D::mutex_t::scoped_lock lock(*grid->getMutex());
  grid->setDefaultValue(NO_INFORMATION);
  grid->resetMap(0, 0, grid->getSizeInCellsX(), grid->getSizeInCellsY());
  received_ = false;
  {
    std::lock_guard<std::mutex> status_lock(status_mutex_);
    last_grid_stamp_ = ros::Time();
  }
  layered_costmap_->setCurrent(false);
}

bool Costmap2DROS::isCurrent() const
{
  if (!received_)
    return false;
  if (costmap_timeout_ <= 0.0)
    return true;
  std::lock_guard<std::mutex> lock(status_mutex_);
  return (ros::Time::now() - last_update_).toSec() <= costmap_timeout_;
}

std::string Costmap2DROS::getLastRejection() const
{
  std::lock_guard<std::mutex> lock(status_mutex_);
  return last_rejection_;
}

ros::Time Costmap2DROS::getLastGridStamp() const
{
  std::lock_guard<std::mutex> lock(status_mutex_);
  return last_grid_stamp_;
}

void Costmap2DROS::costmapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg)
{
  if (paused_)
    return;
  const auto& info = msg->info;
  std::string problem;
  if (!msg->header.frame_id.empty() && msg->header.frame_id != global_frame_)
    problem = "grid frame '" + msg->header.frame_id + "' is not the costmap's global_frame '" + global_frame_ + "'";
  else if (info.width == 0 || info.height == 0)
    problem = "grid has zero width or height";
  else if (!std::isfinite(info.resolution) || info.resolution <= 0.0f)
    problem = "grid resolution must be finite and > 0";
  else if (msg->data.size() != static_cast<size_t>(info.width) * info.height)
    problem = "grid data has " + std::to_string(msg->data.size()) + " cells but width*height is " +
              std::to_string(static_cast<size_t>(info.width) * info.height);
  else if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y))
    problem = "grid origin is not finite";
  else if (std::fabs(tf2::getYaw(info.origin.orientation)) > 1e-6)
    problem = "grid origin is rotated; costmap grids are axis-aligned";
  if (!problem.empty())
  {
    ROS_ERROR_THROTTLE(5.0, "Costmap2DROS %s: refused a grid on %s: %s", name_.c_str(), costmap_sub_.getTopic().c_str(),
                       problem.c_str());
    std::lock_guard<std::mutex> lock(status_mutex_);
    last_rejection_ = problem;
    return;
  }
  Costmap2D* grid = getCostmap();
  const double resolution = decimalResolution(info.resolution);
  {
    Costmap2D::mutex_t::scoped_lock lock(*grid->getMutex());
    if (grid->getSizeInCellsX() != info.width || grid->getSizeInCellsY() != info.height ||
        grid->getResolution() != resolution || grid->getOriginX() != info.origin.position.x ||
        grid->getOriginY() != info.origin.position.y)
      grid->resizeMap(info.width, info.height, resolution, info.origin.position.x, info.origin.position.y);
    std::memcpy(grid->getCharMap(), msg->data.data(), msg->data.size());
  }
  {
    std::lock_guard<std::mutex> lock(status_mutex_);
    last_update_ = ros::Time::now();
    last_grid_stamp_ = msg->header.stamp;
    last_rejection_.clear();
  }
  received_ = true;
  layered_costmap_->setCurrent(true);
}

bool Costmap2DROS::getRobotPose(geometry_msgs::PoseStamped& global_pose) const
{
  geometry_msgs::PoseStamped robot_pose;
  robot_pose.header.frame_id = robot_base_frame_;
  robot_pose.header.stamp = ros::Time();
  robot_pose.pose.orientation.w = 1.0;
  const ros::Time now = ros::Time::now();
  try
  {
    // Prefer the transform at the current time; fall back to the newest one.
    if (tf_.canTransform(global_frame_, robot_base_frame_, now))
      robot_pose.header.stamp = now;
    tf_.transform(robot_pose, global_pose, global_frame_);
  }
  catch (const tf2::TransformException& ex)
  {
    ROS_ERROR_THROTTLE(1.0, "Costmap2DROS %s: no robot pose, %s -> %s: %s", name_.c_str(), robot_base_frame_.c_str(),
                       global_frame_.c_str(), ex.what());
    return false;
  }
  if (!global_pose.header.stamp.isZero() && now.toSec() - global_pose.header.stamp.toSec() > transform_tolerance_)
  {
    ROS_WARN_THROTTLE(1.0,
                      "Costmap2DROS %s: robot pose is %.3f s old, more than transform_tolerance %.3f s",
                      name_.c_str(), now.toSec() - global_pose.header.stamp.toSec(), transform_tolerance_);
    return false;
  }
  return true;
}

void Costmap2DROS::getOrientedFootprint(std::vector<geometry_msgs::Point>& oriented_footprint) const
{
  oriented_footprint.clear();
  geometry_msgs::PoseStamped pose;
  if (!getRobotPose(pose))
    return;
  transformFootprint(pose.pose.position.x, pose.pose.position.y, tf2::getYaw(pose.pose.orientation),
                     padded_footprint_, oriented_footprint);
}
}  // namespace costmap_2d
