// One hybrid cycle (waypoints, clearance, filter, DWA, SAC round trip over ROS), timed.
//
// Run through bench/bench_hybrid_cycle.py, which starts a rosmaster and the SAC service node.
// Arguments: <cycles> <service name> <sac_timeout s> [<period s>]: cycles back to back (period 0) or
// paced at the control period, as move_base runs them. Prints one line per measurement.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <ros/ros.h>

#include "hybrid_local_planner/hybrid/hybrid_planner.h"
#include "hybrid_local_planner/ros/sac_service_client.h"

namespace
{
using hybrid_local_planner::CostmapView;
using hybrid_local_planner::Plan;
using hybrid_local_planner::PlanPose;
using hybrid_local_planner::Pose2D;
using hybrid_local_planner::Velocity2D;
namespace hybrid = hybrid_local_planner::hybrid;
namespace dwa = hybrid_local_planner::dwa;

const unsigned kCells = 120;  // 6 x 6 m at 0.05 m, the robot in the middle
const double kResolution = 0.05;
const double kOrigin = -3.0;

/** A 6 x 6 m rolling window: corridor walls 1.2 m to each side and a person-sized disc 1.2 m ahead. */
std::vector<unsigned char> corridorWithObstacle()
{
  std::vector<unsigned char> cells(kCells * kCells, 0);
  const double inscribed = 0.225, inflation = 0.55;
  for (unsigned my = 0; my < kCells; ++my)
    for (unsigned mx = 0; mx < kCells; ++mx)
    {
      const double x = kOrigin + (mx + 0.5) * kResolution, y = kOrigin + (my + 0.5) * kResolution;
      const double to_wall = std::min(std::abs(y - 1.2), std::abs(y + 1.2));
      const double to_disc = std::max(0.0, std::hypot(x - 1.2, y - 0.05) - 0.25);
      const double d = std::min(to_wall, to_disc);
      unsigned char cost = 0;
      if (d < 0.5 * kResolution)
        cost = 254;
      else if (d <= inscribed)
        cost = 253;
      else if (d <= inflation)
        cost = static_cast<unsigned char>(252 * std::exp(-10.0 * (d - inscribed)));
      cells[my * kCells + mx] = cost;
    }
  return cells;
}

Plan straightPlan()
{
  Plan plan;
  for (int i = 0; i <= 200; ++i)
    plan.push_back(PlanPose{ 0.025 * i, 0.0, 0.0 });
  return plan;
}

dwa::DwaParameters jackalDwa()
{
  dwa::DwaParameters p;  // config/dwa_jackal.yaml
  p.max_vel_trans = p.max_vel_x = 0.5;
  p.min_vel_trans = 0.1;
  p.max_vel_y = p.min_vel_y = 0.0;
  p.max_vel_theta = 1.57;
  p.min_vel_theta = 0.3;
  p.acc_lim_y = 0.0;
  p.xy_goal_tolerance = 0.15;
  p.yaw_goal_tolerance = 0.2;
  p.vx_samples = 6;
  p.vy_samples = 1;
  p.vth_samples = 20;
  return p;
}

/** A SAC source without transport: answers at once (the request is still copied as for the service). */
class InstantSacSource : public hybrid::SacCommandSource
{
public:
  void submit(const hybrid::SacRequest& request) override
  {
    last_ = hybrid_local_planner::SacServiceClient::toServiceRequest(request);
  }
  hybrid::SacReply await(hybrid::SacClock::time_point) override
  {
    hybrid::SacReply reply;
    reply.status = hybrid::SacStatus::kOk;
    reply.linear = 0.3;
    reply.angular = 0.2;
    return reply;
  }

private:
  hybrid_local_planner::SacCommand::Request last_;
};

double percentile(std::vector<double> values, double q)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t index = std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(q * values.size())) - 1);
  return values[index];
}

void report(const char* what, const std::vector<double>& seconds)
{
  std::printf("%s: p50 %.3f ms, p99 %.3f ms, max %.3f ms (n=%zu)\n", what, 1e3 * percentile(seconds, 0.50),
              1e3 * percentile(seconds, 0.99), 1e3 * percentile(seconds, 1.0), seconds.size());
}

/** Runs `cycles` cycles (after 20 unmeasured ones) and reports the cycle time and SAC's part of it. */
void run(const char* label, hybrid::PlannerMode mode, std::shared_ptr<hybrid::SacCommandSource> source, int cycles,
         double sac_timeout, double period, const std::vector<unsigned char>& cells)
{
  hybrid::HybridParameters params;
  params.mode = mode;
  params.sac_timeout = sac_timeout;
  std::unique_ptr<hybrid::DwaClassicalPlanner> dwa(new hybrid::DwaClassicalPlanner(jackalDwa(), 0.2));
  hybrid::HybridPlanner planner(std::move(dwa), params);
  planner.setSacSource(source);
  CostmapView costmap;
  costmap.size_x = costmap.size_y = kCells;
  costmap.resolution = kResolution;
  costmap.origin_x = costmap.origin_y = kOrigin;
  costmap.data = cells.data();
  planner.setCostmap(costmap);
  planner.setFootprint({ { -0.264, -0.225 }, { -0.264, 0.225 }, { 0.264, 0.225 }, { 0.264, -0.225 } });
  planner.setPlan(straightPlan());

  std::vector<double> cycle, latency, wait;
  std::map<std::string, int> drivers, statuses;
  const auto start = std::chrono::steady_clock::now();
  for (int i = -20; i < cycles; ++i)
  {
    // The robot jitters around the start so that every request differs.
    const Pose2D pose{ 0.002 * (i % 7), 0.002 * (i % 5) - 0.004, 0.01 * (i % 3) - 0.01 };
    const Velocity2D velocity{ 0.3, 0.0, 0.05 * (i % 3) };
    const auto t0 = std::chrono::steady_clock::now();
    const hybrid::HybridDecision decision =
        planner.compute(pose, velocity, std::chrono::duration<double>(t0 - start).count());
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (period > 0.0)
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                               std::chrono::duration<double>(period)));
    if (i < 0)
      continue;
    cycle.push_back(elapsed);
    if (decision.sac.requested)
    {
      latency.push_back(decision.sac.latency_s);
      wait.push_back(decision.sac.wait_s);
    }
    ++drivers[hybrid::driverName(decision.driver)];
    ++statuses[hybrid::sacStatusName(decision.sac.status)];
  }
  std::string counts;
  for (const auto& entry : drivers)
    counts += " " + entry.first + "=" + std::to_string(entry.second);
  counts += ";";
  for (const auto& entry : statuses)
    counts += " sac " + entry.first + "=" + std::to_string(entry.second);
  std::printf("%s:%s\n", label, counts.c_str());
  report((std::string(label) + ", whole cycle").c_str(), cycle);
  if (!latency.empty())
  {
    report((std::string(label) + ", SAC request to answer").c_str(), latency);
    report((std::string(label) + ", waiting for SAC after DWA").c_str(), wait);
  }
}
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "bench_hybrid_cycle", ros::init_options::AnonymousName);
  const int cycles = argc > 1 ? std::atoi(argv[1]) : 1000;
  const std::string service = argc > 2 ? argv[2] : "/sac_planner_service/sac_command";
  const double sac_timeout = argc > 3 ? std::atof(argv[3]) : hybrid::HybridParameters().sac_timeout;
  const double period = argc > 4 ? std::atof(argv[4]) : 0.0;
  const std::vector<unsigned char> cells = corridorWithObstacle();

  auto client = std::make_shared<hybrid_local_planner::SacServiceClient>(service, 0.2);
  // Connect first: the first call looks the service up.
  std::string last_error;
  for (int i = 0; i < 100 && !client->connected(); ++i)
  {
    hybrid_local_planner::SacCommand::Request probe;
    client->submitRequest(probe);
    last_error = client->awaitAnswer(std::chrono::steady_clock::now() + std::chrono::seconds(2)).error;
    ros::WallDuration(0.1).sleep();
  }
  if (!client->connected())
  {
    std::fprintf(stderr, "cannot reach %s: %s\n", service.c_str(), last_error.c_str());
    return 1;
  }
  if (period > 0.0)
    std::printf("sac_timeout %.3f s, %d cycles each, one every %.3f s, 6 x 6 m costmap at 0.05 m\n", sac_timeout,
                cycles, period);
  else
    std::printf("sac_timeout %.3f s, %d cycles each, back to back, 6 x 6 m costmap at 0.05 m\n", sac_timeout, cycles);
  run("hybrid, SAC over ROS", hybrid::PlannerMode::kHybrid, client, cycles, sac_timeout, period, cells);
  run("hybrid, in-process SAC source (no service wait)", hybrid::PlannerMode::kHybrid,
      std::make_shared<InstantSacSource>(), cycles, sac_timeout, period, cells);
  run("dwa mode (SAC not asked)", hybrid::PlannerMode::kDwa, nullptr, cycles, sac_timeout, period, cells);
  return 0;
}
