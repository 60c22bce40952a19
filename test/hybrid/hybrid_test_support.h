#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/hybrid/classical_planner.h"
#include "hybrid_local_planner/hybrid/sac_command.h"
#include "hybrid_local_planner/hybrid/waypoints.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace test_support {

/// A costmap that owns its cells.
struct Grid {
  std::vector<std::uint8_t> cells;
  CostmapView view;

  Grid(unsigned int size_x, unsigned int size_y, double resolution, double origin_x = 0.0, double origin_y = 0.0,
       std::uint8_t fill = 0)
      : cells(static_cast<std::size_t>(size_x) * size_y, fill) {
    view.size_x = size_x;
    view.size_y = size_y;
    view.resolution = resolution;
    view.origin_x = origin_x;
    view.origin_y = origin_y;
    view.data = cells.data();
  }

  void set(unsigned int mx, unsigned int my, std::uint8_t cost) {
    cells[static_cast<std::size_t>(my) * view.size_x + mx] = cost;
  }
};

/// Poses from (x0, y) to (x1, y) every `step` metres, yaw 0.
inline Plan straightPlan(double x0, double x1, double y, double step) {
  Plan plan;
  const int n = static_cast<int>(std::lround((x1 - x0) / step));
  for (int i = 0; i <= n; ++i) {
    plan.push_back({x0 + i * step, y, 0.0});
  }
  return plan;
}

/// Waypoints placed by hand.
inline WaypointSet waypointsAt(const std::vector<std::pair<double, double>>& points) {
  WaypointSet set;
  for (const auto& p : points) {
    set.points.push_back({p.first, p.second, 0.0, 0.0});
  }
  return set;
}

/// A classical planner that answers what it is told and records what it was given.
class FakeClassical : public ClassicalPlanner {
 public:
  ClassicalCommand answer;
  VelocityLimits limits;
  double period = 0.1;
  int plans_set = 0;
  int computes = 0;
  bool goal_reached = false;
  /// Called inside computeCommand (e.g. to make time pass while SAC works).
  std::function<void()> during_compute;

  FakeClassical() {
    answer.valid = true;
    answer.cmd.vx = 0.3;
    answer.cmd.vth = 0.1;
    answer.source = "dwa";
  }
  void setPlan(const Plan&) override { ++plans_set; }
  void updatePlan(const Plan&) override {}
  void setCostmap(const CostmapView&) override {}
  void setFootprint(const Footprint&) override {}
  ClassicalCommand computeCommand(const Pose2D&, const Velocity2D&) override {
    ++computes;
    if (during_compute) {
      during_compute();
    }
    return answer;
  }
  bool isGoalReached(const Pose2D&, const Velocity2D&) override { return goal_reached; }
  VelocityLimits velocityLimits() const override { return limits; }
  double controlPeriod() const override { return period; }
};

/// A SAC source whose answer is given by a function of the request and the deadline.
class FakeSac : public SacCommandSource {
 public:
  std::function<SacReply(const SacRequest&, SacClock::time_point)> behaviour;
  int submits = 0;
  int awaits = 0;
  SacRequest last_request;

  void submit(const SacRequest& request) override {
    ++submits;
    last_request = request;
  }
  SacReply await(SacClock::time_point deadline) override {
    ++awaits;
    return behaviour(last_request, deadline);
  }
};

/// A reply with status kOk and the given command.
inline SacReply okReply(double linear, double angular) {
  SacReply reply;
  reply.status = SacStatus::kOk;
  reply.linear = linear;
  reply.angular = angular;
  return reply;
}

}  // namespace test_support
}  // namespace hybrid
}  // namespace hybrid_local_planner
