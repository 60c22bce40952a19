/**
 * @file footprint.h
 * @brief Robot footprint helpers of costmap_2d (compatibility subset).
 */
#ifndef COSTMAP_2D_FOOTPRINT_H
#define COSTMAP_2D_FOOTPRINT_H

#include <string>
#include <vector>

#include <geometry_msgs/Point.h>
#include <geometry_msgs/Point32.h>
#include <geometry_msgs/Polygon.h>
#include <ros/node_handle.h>
#include <xmlrpcpp/XmlRpcValue.h>

namespace costmap_2d
{
/**
 * @brief Inscribed and circumscribed radius of a footprint.
 *
 * min_dist is the smallest distance from the robot origin to any vertex or edge, max_dist the
 * largest.
 */
void calculateMinAndMaxDistances(const std::vector<geometry_msgs::Point>& footprint, double& min_dist,
                                 double& max_dist);

/** @brief Point to Point32. */
geometry_msgs::Point32 toPoint32(geometry_msgs::Point pt);
/** @brief Point32 to Point. */
geometry_msgs::Point toPoint(geometry_msgs::Point32 pt);
/** @brief Point list to Polygon. */
geometry_msgs::Polygon toPolygon(std::vector<geometry_msgs::Point> pts);
/** @brief Polygon to point list. */
std::vector<geometry_msgs::Point> toPointVector(geometry_msgs::Polygon polygon);

/**
 * @brief Place a robot-frame footprint at pose (x, y, theta).
 * @param oriented_footprint Filled with the moved vertices.
 */
void transformFootprint(double x, double y, double theta, const std::vector<geometry_msgs::Point>& footprint_spec,
                        std::vector<geometry_msgs::Point>& oriented_footprint);

/** @brief Move every coordinate `padding` metres away from zero, by its sign (zero stays zero). */
void padFootprint(std::vector<geometry_msgs::Point>& footprint, double padding);

/** @brief A 16-vertex polygon approximating a circle of the given radius. */
std::vector<geometry_msgs::Point> makeFootprintFromRadius(double radius);

/**
 * @brief Parse a footprint written as "[[x1, y1], [x2, y2], ...]".
 * @return false (and an error logged) if the text is malformed or has fewer than 3 points.
 */
bool makeFootprintFromString(const std::string& footprint_string, std::vector<geometry_msgs::Point>& footprint);

/**
 * @brief Parse a footprint given as an XmlRpc list of [x, y] pairs.
 * @throws std::runtime_error naming full_param_name if the value is malformed.
 */
std::vector<geometry_msgs::Point> makeFootprintFromXMLRPC(XmlRpc::XmlRpcValue& footprint_xmlrpc,
                                                          const std::string& full_param_name);

/**
 * @brief Read `footprint` (string or list) or else `robot_radius` (default 0.46) from a NodeHandle.
 */
std::vector<geometry_msgs::Point> makeFootprintFromParams(ros::NodeHandle& nh);
}  // namespace costmap_2d

#endif  // COSTMAP_2D_FOOTPRINT_H
