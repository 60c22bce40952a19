#include "hybrid_local_planner/hybrid/moving_guard.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace hybrid_local_planner {
namespace hybrid {
namespace {

/// Longest braking path followed (s): a tiny deceleration limit must not make a cycle slow.
constexpr double kMaxBrakingTime = 5.0;

/// Most moving cells checked per cycle (the nearest to the robot): a costmap that jumped (a relocalisation)
/// makes every lethal cell new, and the checks must stay within the cycle.
constexpr std::size_t kMaxMovingCells = 1000;

std::vector<FootprintPoint> placed(const Footprint& footprint, const Pose2D& pose) {
  const double c = std::cos(pose.yaw);
  const double s = std::sin(pose.yaw);
  std::vector<FootprintPoint> out;
  out.reserve(footprint.size());
  for (const FootprintPoint& p : footprint) {
    out.push_back({pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y});
  }
  return out;
}

CostmapView viewOf(const std::vector<std::uint8_t>& costs, unsigned int size_x, unsigned int size_y,
                   double resolution, double origin_x, double origin_y) {
  CostmapView view;
  view.size_x = size_x;
  view.size_y = size_y;
  view.resolution = resolution;
  view.origin_x = origin_x;
  view.origin_y = origin_y;
  view.data = costs.data();
  return view;
}

/// Smallest distance from the placed footprint to any of the points.
double gapTo(const std::vector<FootprintPoint>& points, const std::vector<FootprintPoint>& polygon) {
  double best = std::numeric_limits<double>::infinity();
  for (const FootprintPoint& p : points) {
    best = std::min(best, polygonDistance(p.x, p.y, polygon));
  }
  return best;
}

/// First time along the path at which the footprint is within a moving cell's reach; negative when never.
double reachTime(const std::vector<FootprintPoint>& points, const Footprint& footprint,
                 const std::vector<std::pair<double, Pose2D>>& path, const MovingGuardOptions& o) {
  for (const auto& [t, pose] : path) {
    const double reach = o.obstacle_speed * (t + o.anticipation) + o.clearance;
    if (gapTo(points, placed(footprint, pose)) < reach) {
      return t;
    }
  }
  return -1.0;
}

/// No lethal cell under the footprint moved `distance` straight back (false when it leaves the costmap).
bool rearClear(const CostmapView& costmap, const Footprint& footprint, const Pose2D& pose, double distance) {
  Pose2D back = pose;
  back.x -= distance * std::cos(pose.yaw);
  back.y -= distance * std::sin(pose.yaw);
  const std::vector<FootprintPoint> polygon = placed(footprint, back);
  double lo_x = std::numeric_limits<double>::infinity();
  double lo_y = lo_x;
  double hi_x = -lo_x;
  double hi_y = -lo_x;
  for (const FootprintPoint& p : polygon) {
    lo_x = std::min(lo_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_x = std::max(hi_x, p.x);
    hi_y = std::max(hi_y, p.y);
  }
  unsigned int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  if (!costmap.worldToMap(lo_x, lo_y, x0, y0) || !costmap.worldToMap(hi_x, hi_y, x1, y1)) {
    return false;
  }
  for (unsigned int my = y0; my <= y1; ++my) {
    for (unsigned int mx = x0; mx <= x1; ++mx) {
      double wx = 0.0, wy = 0.0;
      costmap.mapToWorld(mx, my, wx, wy);
      if (polygonDistance(wx, wy, polygon) <= 0.5 * costmap.resolution &&
          costmap.getCost(mx, my) == cost_values::kLethalObstacle) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

double polygonDistance(double x, double y, const std::vector<FootprintPoint>& polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) {
    return std::numeric_limits<double>::infinity();
  }
  double best = std::numeric_limits<double>::infinity();
  bool all_left = true;
  bool all_right = true;
  for (std::size_t i = 0; i < n; ++i) {
    const FootprintPoint& a = polygon[i];
    const FootprintPoint& b = polygon[(i + 1) % n];
    const double ex = b.x - a.x;
    const double ey = b.y - a.y;
    const double px = x - a.x;
    const double py = y - a.y;
    const double len2 = ex * ex + ey * ey;
    const double t = len2 > 1e-12 ? std::clamp((px * ex + py * ey) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(px - t * ex, py - t * ey));
    const double cross = ex * py - ey * px;
    all_left = all_left && cross >= 0.0;
    all_right = all_right && cross <= 0.0;
  }
  return (n >= 3 && (all_left || all_right)) ? 0.0 : best;
}

std::vector<std::pair<double, Pose2D>> brakingPath(const Pose2D& pose, double linear, double angular, double hold,
                                                   double decel, double step) {
  const double stop = std::fabs(linear) / decel;
  const double total = std::min(hold + stop, kMaxBrakingTime);
  const int n = std::max(1, static_cast<int>(std::ceil(total / step)));
  const double dt = total / n;
  std::vector<std::pair<double, Pose2D>> out;
  out.reserve(n + 1);
  out.emplace_back(0.0, pose);
  Pose2D p = pose;
  for (int i = 1; i <= n; ++i) {
    const double mid = (i - 0.5) * dt;
    const double scale = (mid <= hold || stop <= 0.0) ? 1.0 : std::max(0.0, 1.0 - (mid - hold) / stop);
    const double v = linear * scale;
    const double w = angular * scale;
    const double heading = p.yaw + 0.5 * w * dt;
    p.x += v * std::cos(heading) * dt;
    p.y += v * std::sin(heading) * dt;
    p.yaw += w * dt;
    out.emplace_back(i * dt, p);
  }
  return out;
}

std::vector<FootprintPoint> movingCells(const CostmapView& now, const CostmapView& before, const Pose2D& before_pose,
                                        double min_shift, double sensing_range) {
  std::vector<FootprintPoint> out;
  if (now.empty() || before.empty() || std::fabs(now.resolution - before.resolution) > 1e-9) {
    return out;
  }
  const int r = static_cast<int>(std::floor(min_shift / before.resolution + 1e-9));
  const double r2 = (min_shift / before.resolution) * (min_shift / before.resolution) + 1e-9;
  for (unsigned int my = 0; my < now.size_y; ++my) {
    for (unsigned int mx = 0; mx < now.size_x; ++mx) {
      if (now.getCost(mx, my) != cost_values::kLethalObstacle) {
        continue;
      }
      double wx = 0.0, wy = 0.0;
      now.mapToWorld(mx, my, wx, wy);
      if (std::hypot(wx - before_pose.x, wy - before_pose.y) > sensing_range) {
        continue;
      }
      unsigned int ox = 0, oy = 0;
      if (!before.worldToMap(wx, wy, ox, oy) || before.getCost(ox, oy) == cost_values::kNoInformation) {
        continue;
      }
      bool near_old = false;
      for (int dy = -r; dy <= r && !near_old; ++dy) {
        for (int dx = -r; dx <= r && !near_old; ++dx) {
          if (dx * dx + dy * dy > r2) {
            continue;
          }
          const long cx = static_cast<long>(ox) + dx;
          const long cy = static_cast<long>(oy) + dy;
          if (cx < 0 || cy < 0 || cx >= static_cast<long>(before.size_x) || cy >= static_cast<long>(before.size_y)) {
            continue;
          }
          near_old = before.getCost(static_cast<unsigned int>(cx), static_cast<unsigned int>(cy)) ==
                     cost_values::kLethalObstacle;
        }
      }
      if (!near_old) {
        out.push_back({wx, wy});
      }
    }
  }
  return out;
}

void MovingObstacleGuard::keep(const CostmapView& costmap, const Pose2D& pose, double now, double max_age) {
  Frame frame;
  frame.stamp = now;
  frame.pose = pose;
  frame.size_x = costmap.size_x;
  frame.size_y = costmap.size_y;
  frame.resolution = costmap.resolution;
  frame.origin_x = costmap.origin_x;
  frame.origin_y = costmap.origin_y;
  frame.costs.assign(costmap.data, costmap.data + costmap.cellCount());
  while (!frames_.empty() && now - frames_.front().stamp > max_age) {
    frames_.pop_front();
  }
  frames_.push_back(std::move(frame));
}

void MovingObstacleGuard::reset() {
  frames_.clear();
  last_moving_.clear();
  have_last_ = false;
}

MovingGuardResult MovingObstacleGuard::apply(const Velocity2D& command, const Velocity2D& velocity, const Pose2D& pose,
                                             const Footprint& footprint, const CostmapView& costmap, double now,
                                             double period, double decel, const MovingGuardOptions& o,
                                             bool check) {
  MovingGuardResult result;
  result.command = command;
  if (!o.enabled || costmap.empty() || !std::isfinite(now) || !(decel > 0.0) || !(period > 0.0)) {
    return result;
  }
  if (!frames_.empty() && now < frames_.back().stamp) {
    reset();  // time went backwards: a new run
  }
  if (!check) {
    keep(costmap, pose, now, o.history + period);
    return result;
  }
  // The kept frame nearest `history` before now and at least min_history old.
  const Frame* before = nullptr;
  for (const Frame& f : frames_) {
    const double age = now - f.stamp;
    if (age >= o.min_history - 1e-9 && (before == nullptr || std::fabs(age - o.history) <
                                                                 std::fabs(now - before->stamp - o.history))) {
      before = &f;
    }
  }
  std::vector<FootprintPoint> points;
  if (before != nullptr) {
    points = movingCells(costmap,
                         viewOf(before->costs, before->size_x, before->size_y, before->resolution, before->origin_x,
                                before->origin_y),
                         before->pose, o.min_shift, o.sensing_range);
  }
  if (points.size() > kMaxMovingCells) {
    const auto nearer = [&pose](const FootprintPoint& a, const FootprintPoint& b) {
      return std::hypot(a.x - pose.x, a.y - pose.y) < std::hypot(b.x - pose.x, b.y - pose.y);
    };
    std::nth_element(points.begin(), points.begin() + kMaxMovingCells, points.end(), nearer);
    points.resize(kMaxMovingCells);
  }
  const std::vector<FootprintPoint> found = points;
  if (o.confirm && !points.empty()) {
    std::vector<FootprintPoint> kept;
    if (have_last_) {
      const double reach = o.obstacle_speed * (now - last_stamp_) + o.min_shift;
      for (const FootprintPoint& p : points) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const FootprintPoint& q : last_moving_) {
          nearest = std::min(nearest, std::hypot(p.x - q.x, p.y - q.y));
        }
        if (nearest <= reach && (!o.advance || nearest >= o.min_shift)) {
          kept.push_back(p);
        }
      }
    }
    points.swap(kept);
  }
  const bool compared = before != nullptr;
  if (compared) {
    last_moving_ = found;
    last_stamp_ = now;
    have_last_ = true;
  }
  keep(costmap, pose, now, o.history + period);  // may drop the frame `before` points to

  if (!compared || footprint.size() < 3) {
    return result;
  }
  result.checked = true;
  result.moving_cells = static_cast<int>(points.size());
  if (points.empty()) {
    return result;
  }
  result.gap = gapTo(points, placed(footprint, pose));
  const double t = reachTime(points, footprint, brakingPath(pose, command.vx, command.vth, period, decel), o);
  if (t < 0.0) {
    return result;
  }
  result.replaced = true;
  result.reach_time = t;
  result.command = Velocity2D{};
  std::ostringstream why;
  why << result.moving_cells << " moving cells " << result.gap << " m from the footprint: the command ("
      << command.vx << ", " << command.vth << ") comes within their reach after " << t << " s; ";
  if (o.back_off) {
    const auto stand = brakingPath(pose, std::max(0.0, velocity.vx), 0.0, 0.0, decel);
    if (reachTime(points, footprint, stand, o) >= 0.0 &&
        rearClear(costmap, footprint, pose, o.back_speed * (period + o.anticipation) + 0.05)) {
      result.backed_off = true;
      result.command.vx = -o.back_speed;
      why << "backing away";
      result.reason = why.str();
      return result;
    }
  }
  why << "stop";
  result.reason = why.str();
  return result;
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
