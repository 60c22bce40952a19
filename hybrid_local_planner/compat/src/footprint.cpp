#include <costmap_2d/footprint.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <ros/console.h>

namespace costmap_2d
{
namespace
{
double distanceToSegment(double px, double py, double x0, double y0, double x1, double y1)
{
  const double dx = x1 - x0;
  const double dy = y1 - y0;
  const double length_sq = dx * dx + dy * dy;
  double t = length_sq > 0.0 ? ((px - x0) * dx + (py - y0) * dy) / length_sq : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

double signOrZero(double v)
{
  return v < 0.0 ? -1.0 : (v > 0.0 ? 1.0 : 0.0);
}

double xmlRpcNumber(XmlRpc::XmlRpcValue& value, const std::string& full_param_name)
{
  if (value.getType() == XmlRpc::XmlRpcValue::TypeInt)
    return static_cast<int>(value);
  if (value.getType() == XmlRpc::XmlRpcValue::TypeDouble)
    return static_cast<double>(value);
  throw std::runtime_error("footprint parameter " + full_param_name + " holds a value that is not a number");
}
}  // namespace

void calculateMinAndMaxDistances(const std::vector<geometry_msgs::Point>& footprint, double& min_dist,
                                 double& max_dist)
{
  min_dist = std::numeric_limits<double>::max();
  max_dist = 0.0;
  if (footprint.empty())
    return;
  for (size_t i = 0; i < footprint.size(); ++i)
  {
    const geometry_msgs::Point& a = footprint[i];
    const geometry_msgs::Point& b = footprint[(i + 1) % footprint.size()];
    const double vertex_dist = std::hypot(a.x, a.y);
    const double edge_dist = distanceToSegment(0.0, 0.0, a.x, a.y, b.x, b.y);
    min_dist = std::min(min_dist, std::min(vertex_dist, edge_dist));
    max_dist = std::max(max_dist, std::max(vertex_dist, edge_dist));
  }
}

geometry_msgs::Point32 toPoint32(geometry_msgs::Point pt)
{
  geometry_msgs::Point32 out;
  out.x = pt.x;
  out.y = pt.y;
  out.z = pt.z;
  return out;
}

geometry_msgs::Point toPoint(geometry_msgs::Point32 pt)
{
  geometry_msgs::Point out;
  out.x = pt.x;
  out.y = pt.y;
  out.z = pt.z;
  return out;
}

geometry_msgs::Polygon toPolygon(std::vector<geometry_msgs::Point> pts)
{
  geometry_msgs::Polygon polygon;
  for (const auto& p : pts)
    polygon.points.push_back(toPoint32(p));
  return polygon;
}

std::vector<geometry_msgs::Point> toPointVector(geometry_msgs::Polygon polygon)
{
  std::vector<geometry_msgs::Point> pts;
  for (const auto& p : polygon.points)
    pts.push_back(toPoint(p));
  return pts;
}

void transformFootprint(double x, double y, double theta, const std::vector<geometry_msgs::Point>& footprint_spec,
                        std::vector<geometry_msgs::Point>& oriented_footprint)
{
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  oriented_footprint.clear();
  oriented_footprint.reserve(footprint_spec.size());
  for (const auto& p : footprint_spec)
  {
    geometry_msgs::Point q;
    q.x = x + p.x * c - p.y * s;
    q.y = y + p.x * s + p.y * c;
    oriented_footprint.push_back(q);
  }
}

void padFootprint(std::vector<geometry_msgs::Point>& footprint, double padding)
{
  for (auto& p : footprint)
  {
    p.x += signOrZero(p.x) * padding;
    p.y += signOrZero(p.y) * padding;
  }
}

std::vector<geometry_msgs::Point> makeFootprintFromRadius(double radius)
{
  const int vertices = 16;
  std::vector<geometry_msgs::Point> points;
  for (int i = 0; i < vertices; ++i)
  {
    const double angle = i * 2.0 * M_PI / vertices;
    geometry_msgs::Point p;
    p.x = std::cos(angle) * radius;
    p.y = std::sin(angle) * radius;
    points.push_back(p);
  }
  return points;
}

bool makeFootprintFromString(const std::string& footprint_string, std::vector<geometry_msgs::Point>& footprint)
{
  // Accept "[[x, y], [x, y], ...]": read numbers in order, checking the bracket structure.
  std::vector<double> numbers;
  int depth = 0;
  int numbers_in_pair = 0;
  size_t i = 0;
  const auto fail = [&](const std::string& why) {
    ROS_ERROR("Cannot parse footprint string '%s': %s", footprint_string.c_str(), why.c_str());
    return false;
  };
  while (i < footprint_string.size())
  {
    const char ch = footprint_string[i];
    if (ch == '[')
    {
      ++depth;
      if (depth > 2)
        return fail("brackets nested deeper than [[x, y], ...]");
      numbers_in_pair = 0;
      ++i;
    }
    else if (ch == ']')
    {
      if (depth == 2 && numbers_in_pair != 2)
        return fail("each point needs exactly two numbers");
      --depth;
      if (depth < 0)
        return fail("unbalanced ']'");
      ++i;
    }
    else if (ch == ',' || std::isspace(static_cast<unsigned char>(ch)))
    {
      ++i;
    }
    else
    {
      if (depth != 2)
        return fail("a number outside a [x, y] pair");
      size_t used = 0;
      double value = 0.0;
      try
      {
        value = std::stod(footprint_string.substr(i), &used);
      }
      catch (const std::exception&)
      {
        return fail("unexpected character '" + std::string(1, ch) + "'");
      }
      if (!std::isfinite(value))
        return fail("a coordinate is not finite");
      numbers.push_back(value);
      ++numbers_in_pair;
      i += used;
    }
  }
  if (depth != 0)
    return fail("unbalanced '['");
  if (numbers.size() < 6)
    return fail("a footprint needs at least 3 points");
  footprint.clear();
  for (size_t k = 0; k + 1 < numbers.size(); k += 2)
  {
    geometry_msgs::Point p;
    p.x = numbers[k];
    p.y = numbers[k + 1];
    footprint.push_back(p);
  }
  return true;
}

std::vector<geometry_msgs::Point> makeFootprintFromXMLRPC(XmlRpc::XmlRpcValue& footprint_xmlrpc,
                                                          const std::string& full_param_name)
{
  if (footprint_xmlrpc.getType() != XmlRpc::XmlRpcValue::TypeArray || footprint_xmlrpc.size() < 3)
    throw std::runtime_error("footprint parameter " + full_param_name +
                             " must be a list of at least 3 [x, y] points");
  std::vector<geometry_msgs::Point> footprint;
  for (int i = 0; i < footprint_xmlrpc.size(); ++i)
  {
    XmlRpc::XmlRpcValue point = footprint_xmlrpc[i];
    if (point.getType() != XmlRpc::XmlRpcValue::TypeArray || point.size() != 2)
      throw std::runtime_error("footprint parameter " + full_param_name + ": point " + std::to_string(i) +
                               " is not an [x, y] pair");
    geometry_msgs::Point p;
    p.x = xmlRpcNumber(point[0], full_param_name);
    p.y = xmlRpcNumber(point[1], full_param_name);
    footprint.push_back(p);
  }
  return footprint;
}

std::vector<geometry_msgs::Point> makeFootprintFromParams(ros::NodeHandle& nh)
{
  std::string full_param_name;
  if (nh.searchParam("footprint", full_param_name))
  {
    XmlRpc::XmlRpcValue value;
    nh.getParam(full_param_name, value);
    if (value.getType() == XmlRpc::XmlRpcValue::TypeString)
    {
      std::vector<geometry_msgs::Point> footprint;
      if (makeFootprintFromString(static_cast<std::string>(value), footprint))
        return footprint;
    }
    else if (value.getType() == XmlRpc::XmlRpcValue::TypeArray)
    {
      try
      {
        return makeFootprintFromXMLRPC(value, full_param_name);
      }
      catch (const std::runtime_error& e)
      {
        ROS_ERROR("%s; using robot_radius instead", e.what());
      }
    }
  }
  double robot_radius = 0.46;
  if (nh.searchParam("robot_radius", full_param_name))
    nh.param(full_param_name, robot_radius, robot_radius);
  return makeFootprintFromRadius(robot_radius);
}
}  // namespace costmap_2d
