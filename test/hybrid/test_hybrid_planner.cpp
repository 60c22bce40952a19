#include <gtest/gtest.h>

#include <cmath>
#include <future>
#include <memory>
#include <stdexcept>
#include <thread>

#include "hybrid_test_support.h"
#include "hybrid_local_planner/dwa/local_planner.h"
#include "hybrid_local_planner/hybrid/hybrid_planner.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

using test_support::FakeClassical;
using test_support::FakeSac;
using test_support::Grid;
using test_support::okReply;
using test_support::straightPlan;

// 2 x 2 m at 10 cm. Robot in cell (2, 10); plan along row 10 to x = 1.95; four waypoints 0.3 m apart at
// x = 0.55, 0.85, 1.15, 1.45 (cells 5, 8, 11, 14). An obstacle in cell (10, 10) blocks the path.
const Pose2D kRobot{0.25, 1.05, 0.0};
const Velocity2D kStill{0.0, 0.0, 0.0};

struct Rig {
  Grid grid{20, 20, 0.1};
  FakeClassical* classical = nullptr;
  std::shared_ptr<FakeSac> sac = std::make_shared<FakeSac>();
  std::unique_ptr<HybridPlanner> planner;
  double now = 0.0;

  explicit Rig(HybridParameters params = {}) {
    params.num_waypoints = 4;
    params.waypoint_spacing = 0.3;
    auto fake = std::make_unique<FakeClassical>();
    classical = fake.get();
    planner = std::make_unique<HybridPlanner>(std::move(fake), params);
    planner->setCostmap(grid.view);
    planner->setPlan(straightPlan(0.25, 1.95, 1.05, 0.1));
    sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(0.2, -0.3); };
    planner->setSacSource(sac);
  }
  void block() { grid.set(10, 10, 254); }
  void clear() { grid.set(10, 10, 0); }
  HybridDecision cycle(const Pose2D& pose = kRobot, const Velocity2D& velocity = kStill) {
    now += 0.1;
    return planner->compute(pose, velocity, now);
  }
};

HybridParameters withMode(PlannerMode mode) {
  HybridParameters p;
  p.mode = mode;
  return p;
}

TEST(HybridPlanner, SwitchesToSacAfterThreeBlockedVerdictsAndBackWhenClear) {
  HybridParameters p;
  p.sac_goal_rule = SacGoalRule::kFirstFree;  // the seed's rule (the other two pick past the blocked stretch)
  Rig rig(p);
  const HybridDecision clear = rig.cycle();
  EXPECT_TRUE(clear.valid);
  EXPECT_EQ(clear.driver, Driver::kDwa);
  EXPECT_EQ(clear.reason, ModeReason::kPathClear);
  EXPECT_DOUBLE_EQ(clear.command.vx, 0.3);
  ASSERT_EQ(clear.waypoints.points.size(), 4u);
  EXPECT_NEAR(clear.waypoints.points[3].x, 1.45, 1e-9);
  EXPECT_EQ(clear.sac.status, SacStatus::kOk);  // both planners run every cycle

  rig.block();
  const HybridDecision b1 = rig.cycle();
  const HybridDecision b2 = rig.cycle();
  const HybridDecision b3 = rig.cycle();
  EXPECT_TRUE(b1.verdict.blocked);
  EXPECT_NEAR(b1.verdict.blocked_distance, 0.8, 1e-9);
  EXPECT_EQ(b1.driver, Driver::kDwa);
  EXPECT_EQ(b2.driver, Driver::kDwa);
  EXPECT_FALSE(b2.filter.blocked);
  EXPECT_EQ(b3.driver, Driver::kSac);
  EXPECT_EQ(b3.reason, ModeReason::kPathBlocked);
  EXPECT_TRUE(b3.filter.blocked);
  EXPECT_TRUE(b3.path_blocked);
  // SAC's answer, held to the limits: from rest within 0.1 s, 0.2 m/s is allowed; -0.3 rad/s too.
  EXPECT_DOUBLE_EQ(b3.command.vx, 0.2);
  EXPECT_DOUBLE_EQ(b3.command.vth, -0.3);
  // The seed's goal rule: w1 (cell 5) is free.
  EXPECT_EQ(b3.sac_goal.waypoint_index, 0u);
  EXPECT_DOUBLE_EQ(rig.sac->last_request.goal_x, 0.55);

  rig.clear();
  const HybridDecision back = rig.cycle();
  EXPECT_EQ(back.driver, Driver::kDwa);
  EXPECT_EQ(back.reason, ModeReason::kPathClear);
  EXPECT_EQ(rig.sac->submits, 5);
  EXPECT_EQ(back.fallback_count, 0u);
}

TEST(HybridPlanner, SacRequestGoesOutBeforeTheClassicalPlannerRuns) {
  Rig rig;
  int submits_seen_by_dwa = -1;
  rig.classical->during_compute = [&] { submits_seen_by_dwa = rig.sac->submits; };
  rig.cycle();
  EXPECT_EQ(submits_seen_by_dwa, 1);
  EXPECT_EQ(rig.sac->awaits, 1);
  EXPECT_EQ(rig.sac->last_request.sequence, 1u);
  EXPECT_DOUBLE_EQ(rig.sac->last_request.pose.x, 0.25);
  EXPECT_EQ(rig.sac->last_request.costmap.data, rig.grid.view.data);
}

TEST(HybridPlanner, ForcedDwaNeverAsksSac) {
  Rig rig(withMode(PlannerMode::kDwa));
  rig.block();
  for (int i = 0; i < 4; ++i) {
    const HybridDecision d = rig.cycle();
    EXPECT_EQ(d.driver, Driver::kDwa);
    EXPECT_EQ(d.reason, ModeReason::kForcedDwa);
    EXPECT_EQ(d.sac.status, SacStatus::kNotAsked);
    EXPECT_TRUE(d.verdict.blocked);  // still checked and shown
  }
  EXPECT_EQ(rig.sac->submits, 0);
}

TEST(HybridPlanner, ForcedSacDrivesOnAClearPathWithTheSameGoal) {
  HybridParameters p = withMode(PlannerMode::kSac);
  p.sac_goal_rule = SacGoalRule::kFirstFree;  // waypoint 0; the visible rule would look farther along the clear path
  Rig rig(p);
  const HybridDecision d = rig.cycle();
  EXPECT_EQ(d.driver, Driver::kSac);
  EXPECT_EQ(d.reason, ModeReason::kForcedSac);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.2);
  EXPECT_EQ(d.sac_goal.waypoint_index, 0u);
  EXPECT_EQ(rig.classical->computes, 1);  // DWA still runs (goal handling, display)
}

TEST(HybridPlanner, GoalHandlingDrivesWhateverTheVerdict) {
  Rig rig;
  rig.block();
  rig.classical->answer.goal_handling = true;
  rig.classical->answer.source = "stop_rotate";
  rig.classical->answer.cmd = {0.0, 0.0, 0.4};
  HybridDecision d;
  for (int i = 0; i < 4; ++i) {
    d = rig.cycle();
  }
  EXPECT_TRUE(d.filter.blocked);
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_EQ(d.reason, ModeReason::kGoalHandling);
  EXPECT_DOUBLE_EQ(d.command.vth, 0.4);
}

TEST(HybridPlanner, NewPlanKeepsTheFilterAndAGoalChangeResetsIt) {
  Rig rig;
  rig.block();
  rig.cycle();
  rig.cycle();
  ASSERT_EQ(rig.cycle().driver, Driver::kSac);
  // A replan to the same goal: the history stays, SAC keeps driving.
  Plan replanned = straightPlan(0.25, 1.95, 1.05, 0.05);
  rig.planner->setPlan(replanned);
  const HybridDecision same = rig.cycle();
  EXPECT_EQ(same.driver, Driver::kSac);
  EXPECT_EQ(same.filter.history.size(), 3u);
  // A new goal: the verdicts start over, three blocked ones are needed again.
  rig.planner->setPlan(straightPlan(0.25, 1.85, 1.05, 0.1));
  const HybridDecision n1 = rig.cycle();
  EXPECT_EQ(n1.driver, Driver::kDwa);
  EXPECT_EQ(n1.filter.history.size(), 1u);
  EXPECT_EQ(rig.cycle().driver, Driver::kDwa);
  EXPECT_EQ(rig.cycle().driver, Driver::kSac);
  EXPECT_EQ(rig.classical->plans_set, 3);
}

TEST(HybridPlanner, WaypointsFollowThePlanRoundAUTurn) {
  Rig rig;
  // Out along y = 0.45 to x = 1.5, up to y = 1.05, back along y = 1.05 to x = 0.25.
  Plan plan = straightPlan(0.25, 1.45, 0.45, 0.1);
  for (int i = 1; i <= 6; ++i) {
    plan.push_back({1.45, 0.45 + 0.1 * i, M_PI / 2});
  }
  for (int i = 1; i <= 12; ++i) {
    plan.push_back({1.45 - 0.1 * i, 1.05, M_PI});
  }
  rig.planner->setPlan(plan);
  const HybridDecision start = rig.cycle({0.25, 0.45, 0.0});
  EXPECT_EQ(start.waypoints.closest_index, 0u);
  // The robot drifts towards the return leg (0.3 m from it, 0.35 m from the way out): the walk stays on the way
  // out, as the return leg is more than the window radius (1 m) of arc ahead.
  const HybridDecision drifted = rig.cycle({0.55, 0.8, 0.0});
  EXPECT_EQ(drifted.waypoints.closest_index, 3u);
  EXPECT_NEAR(drifted.waypoints.points[0].x, 0.85, 1e-9);
  EXPECT_NEAR(drifted.waypoints.points[0].y, 0.45, 1e-9);
  // A new plan starts the search over.
  rig.planner->setPlan(straightPlan(0.25, 1.95, 1.05, 0.1));
  EXPECT_EQ(rig.cycle().waypoints.closest_index, 0u);
}

TEST(HybridPlanner, EveryWaypointBlockedStillGivesSacAGoal) {
  Rig rig;
  for (unsigned int x = 4; x < 20; ++x) {
    rig.grid.set(x, 10, 254);
  }
  HybridDecision d;
  for (int i = 0; i < 3; ++i) {
    d = rig.cycle();
  }
  EXPECT_TRUE(d.sac_goal.all_blocked);
  EXPECT_EQ(d.sac_goal.waypoint_index, 3u);
  EXPECT_NEAR(rig.sac->last_request.goal_x, 1.45, 1e-9);
  EXPECT_EQ(d.driver, Driver::kSac);
}

TEST(HybridPlanner, UnknownCostmapFollowsTheParameter) {
  Rig open;
  std::fill(open.grid.cells.begin(), open.grid.cells.end(), 255);
  HybridDecision d;
  for (int i = 0; i < 3; ++i) {
    d = open.cycle();
  }
  EXPECT_FALSE(d.verdict.blocked);
  EXPECT_EQ(d.driver, Driver::kDwa);

  HybridParameters p;
  p.unknown_is_blocked = true;
  Rig strict(p);
  std::fill(strict.grid.cells.begin(), strict.grid.cells.end(), 255);
  for (int i = 0; i < 3; ++i) {
    d = strict.cycle();
  }
  EXPECT_TRUE(d.verdict.blocked);
  EXPECT_TRUE(d.sac_goal.all_blocked);
  EXPECT_EQ(d.driver, Driver::kSac);
}

// --- The SAC deadline and the fallback ---

void blockAndFill(Rig& rig) {
  rig.block();
  rig.cycle();
  rig.cycle();
}

TEST(HybridPlannerSac, LateAnswerFallsBackToDwaOncePerOutage) {
  HybridParameters p;
  p.sac_timeout = 0.02;
  Rig rig(p);
  blockAndFill(rig);
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point deadline) {
    std::this_thread::sleep_until(deadline);
    SacReply r;
    r.status = SacStatus::kLate;
    r.message = "no answer within the timeout";
    return r;
  };
  const HybridDecision late1 = rig.cycle();
  const HybridDecision late2 = rig.cycle();
  for (const HybridDecision* d : {&late1, &late2}) {
    EXPECT_TRUE(d->valid);
    EXPECT_EQ(d->sac.status, SacStatus::kLate);
    EXPECT_EQ(d->driver, Driver::kDwa);
    EXPECT_EQ(d->reason, ModeReason::kSacFallback);
    EXPECT_TRUE(d->fallback);
    EXPECT_DOUBLE_EQ(d->command.vx, 0.3);
    EXPECT_NE(d->message.find("no answer within the timeout"), std::string::npos) << d->message;
  }
  EXPECT_TRUE(late1.sac.outage_started);
  EXPECT_FALSE(late2.sac.outage_started);
  EXPECT_EQ(late2.fallback_count, 2u);
  EXPECT_EQ(late2.sac_failure_count, 2u);
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(0.1, 0.0); };
  const HybridDecision back = rig.cycle();
  EXPECT_EQ(back.driver, Driver::kSac);
  EXPECT_TRUE(back.sac.outage_ended);
  EXPECT_EQ(back.fallback_count, 2u);
}

/// A source that works on its own thread, as the ROS service client does.
class ThreadedSac : public SacCommandSource {
 public:
  std::promise<void> answered;
  void submit(const SacRequest&) override {
    worker_ = std::async(std::launch::async, [this] {
      answered.set_value();
      return okReply(0.15, 0.05);
    });
  }
  SacReply await(SacClock::time_point deadline) override {
    if (worker_.wait_until(deadline) != std::future_status::ready) {
      SacReply late;
      late.status = SacStatus::kLate;
      return late;
    }
    return worker_.get();
  }

 private:
  std::future<SacReply> worker_;
};

TEST(HybridPlannerSac, SacWorksWhileTheClassicalPlannerComputes) {
  HybridParameters p;
  p.mode = PlannerMode::kSac;
  p.sac_timeout = 5.0;
  Rig rig(p);
  auto sac = std::make_shared<ThreadedSac>();
  std::future<void> answered = sac->answered.get_future();
  rig.planner->setSacSource(sac);
  // DWA's computation only finishes once SAC has answered: that needs the request to be out already.
  bool answered_during_dwa = false;
  rig.classical->during_compute = [&] {
    answered_during_dwa = answered.wait_for(std::chrono::seconds(5)) == std::future_status::ready;
  };
  const HybridDecision d = rig.cycle();
  EXPECT_TRUE(answered_during_dwa);
  EXPECT_EQ(d.sac.status, SacStatus::kOk);
  EXPECT_EQ(d.driver, Driver::kSac);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.15);
}

TEST(HybridPlannerSac, AnAnswerAfterTheDeadlineCountsAsLate) {
  HybridParameters p;
  p.sac_timeout = 0.01;
  Rig rig(p);
  blockAndFill(rig);
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point deadline) {
    std::this_thread::sleep_until(deadline + std::chrono::milliseconds(20));
    return okReply(0.2, 0.0);
  };
  const HybridDecision d = rig.cycle();
  EXPECT_EQ(d.sac.status, SacStatus::kLate);
  EXPECT_NE(d.sac.message.find("after the deadline"), std::string::npos) << d.sac.message;
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_TRUE(d.fallback);
}

TEST(HybridPlannerSac, FailingSourceIsCaught) {
  Rig rig;
  blockAndFill(rig);
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) -> SacReply {
    throw std::runtime_error("connection reset");
  };
  const HybridDecision d = rig.cycle();
  EXPECT_EQ(d.sac.status, SacStatus::kFailed);
  EXPECT_NE(d.sac.message.find("connection reset"), std::string::npos);
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_EQ(d.reason, ModeReason::kSacFallback);
}

TEST(HybridPlannerSac, NonFiniteAnswerIsRefused) {
  Rig rig;
  blockAndFill(rig);
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(NAN, 0.1); };
  const HybridDecision d = rig.cycle();
  EXPECT_EQ(d.sac.status, SacStatus::kNonFinite);
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_TRUE(std::isfinite(d.command.vx));
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(0.1, INFINITY); };
  EXPECT_EQ(rig.cycle().sac.status, SacStatus::kNonFinite);
}

TEST(HybridPlannerSac, RejectedAnswerFallsBack) {
  Rig rig;
  blockAndFill(rig);
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) {
    SacReply r;
    r.status = SacStatus::kRejected;
    r.message = "goal off the costmap";
    return r;
  };
  const HybridDecision d = rig.cycle();
  EXPECT_EQ(d.sac.status, SacStatus::kRejected);
  EXPECT_EQ(d.driver, Driver::kDwa);
}

TEST(HybridPlannerSac, AbsentSourceIsUnavailable) {
  Rig rig;
  rig.planner->setSacSource(nullptr);
  blockAndFill(rig);
  const HybridDecision d = rig.cycle();
  EXPECT_EQ(d.sac.status, SacStatus::kUnavailable);
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_TRUE(d.fallback);
  EXPECT_EQ(d.fallback_count, 1u);
  EXPECT_EQ(d.sac_failure_count, 3u);  // every cycle asked, none answered
}

TEST(HybridPlannerSac, SacAloneStopsWhenSacFails) {
  Rig rig(withMode(PlannerMode::kSac));
  rig.planner->setSacSource(nullptr);
  const HybridDecision d = rig.cycle();
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.driver, Driver::kStop);
  EXPECT_EQ(d.reason, ModeReason::kSacFallback);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.0);
  EXPECT_NE(d.message.find("no SAC source"), std::string::npos) << d.message;
}

// --- Guard and watchdog in the cycle ---

TEST(HybridPlannerCycles, SkippedCyclesKeepTheNumbering) {
  HybridParameters p;
  Rig rig(p);
  EXPECT_EQ(rig.cycle(kRobot, kStill).cycle, 1u);
  // An adapter that cannot read a cycle's inputs numbers it without running the core.
  EXPECT_EQ(rig.planner->skipCycle(), 2u);
  EXPECT_EQ(rig.cycle(kRobot, kStill).cycle, 3u);
}

TEST(HybridPlannerGuard, AbsurdAnswerIsClampedAndRolloutReplacesIt) {
  HybridParameters p;
  p.mode = PlannerMode::kSac;
  Rig rig(p);
  rig.classical->limits.max_vel_x = 0.5;
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(50.0, 0.0); };
  const Velocity2D moving{0.5, 0.0, 0.0};
  HybridDecision d = rig.cycle(kRobot, moving);
  EXPECT_EQ(d.driver, Driver::kSac);
  EXPECT_TRUE(d.sac.guard.clamped);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.5);
  EXPECT_DOUBLE_EQ(d.sac.raw.vx, 50.0);

  p.guard_rollout = true;
  p.guard_horizon = 1.0;
  rig.planner->setParameters([&] {
    HybridParameters q = p;
    q.num_waypoints = 4;
    q.waypoint_spacing = 0.3;
    return q;
  }());
  rig.grid.set(6, 10, 254);  // 0.35 m ahead: reached at 0.5 m/s after 0.7 s, within the horizon
  d = rig.cycle(kRobot, moving);
  EXPECT_TRUE(d.sac.guard.replaced);
  EXPECT_EQ(d.reason, ModeReason::kGuardReplaced);
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.3);
  EXPECT_TRUE(d.fallback);
}

TEST(HybridPlannerGuard, SacMayReverseDownToSacMinVelXEvenWhereDwaMayNot) {
  HybridParameters p;
  p.mode = PlannerMode::kSac;
  Rig rig(p);
  rig.classical->limits.min_vel_x = 0.0;  // DWA never reverses
  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(-0.15, 0.2); };
  HybridDecision d = rig.cycle(kRobot, kStill);
  EXPECT_EQ(d.driver, Driver::kSac);
  EXPECT_FALSE(d.sac.guard.clamped);
  EXPECT_DOUBLE_EQ(d.command.vx, -0.15);  // default sac_min_vel_x -0.2

  rig.sac->behaviour = [](const SacRequest&, SacClock::time_point) { return okReply(-0.5, 0.0); };
  d = rig.cycle(kRobot, kStill);
  EXPECT_TRUE(d.sac.guard.clamped);
  EXPECT_DOUBLE_EQ(d.command.vx, -0.2);

  p.sac_min_vel_x = 0.0;
  rig.planner->setParameters(p);
  d = rig.cycle(kRobot, kStill);
  EXPECT_TRUE(d.sac.guard.clamped);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.0);
}

TEST(HybridPlannerWatchdog, NoProgressLetsSacDriveOnAClearPath) {
  HybridParameters p;
  p.progress_watchdog = true;
  p.stuck_timeout = 0.95;
  Rig rig(p);
  HybridDecision d;
  for (int i = 0; i < 10; ++i) {
    d = rig.cycle();  // 0.1 s apart, the robot does not move
    ASSERT_EQ(d.driver, Driver::kDwa) << i;
  }
  d = rig.cycle();
  EXPECT_TRUE(d.watchdog.stuck);
  EXPECT_FALSE(d.filter.blocked);
  EXPECT_EQ(d.driver, Driver::kSac);
  EXPECT_EQ(d.reason, ModeReason::kStuck);
  // The robot moves 0.35 m along the plan: progress, DWA again.
  d = rig.planner->compute({0.6, 1.05, 0.0}, kStill, rig.now += 0.1);
  EXPECT_FALSE(d.watchdog.stuck);
  EXPECT_EQ(d.driver, Driver::kDwa);
}

// --- Bad input ---

TEST(HybridPlannerBadInput, NonFinitePoseOrVelocityGivesZeroWithTheReason) {
  Rig rig;
  HybridDecision d = rig.cycle({NAN, 1.0, 0.0});
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.reason, ModeReason::kBadInput);
  EXPECT_EQ(d.driver, Driver::kStop);
  EXPECT_NE(d.message.find("pose is not finite"), std::string::npos);
  d = rig.cycle(kRobot, {0.1, 0.0, INFINITY});
  EXPECT_NE(d.message.find("velocity is not finite"), std::string::npos);
  EXPECT_EQ(rig.sac->submits, 0);
  EXPECT_EQ(rig.classical->computes, 0);
}

TEST(HybridPlannerBadInput, EmptyPlanAndPlanOffTheCostmap) {
  Rig rig;
  rig.planner->setPlan({});
  HybridDecision d = rig.cycle();
  EXPECT_EQ(d.reason, ModeReason::kBadInput);
  EXPECT_EQ(d.message, "the global plan is empty");

  rig.planner->setPlan(straightPlan(5.0, 6.0, 5.0, 0.1));
  d = rig.cycle();
  EXPECT_EQ(d.reason, ModeReason::kNoWaypoints);
  EXPECT_EQ(d.driver, Driver::kDwa);  // DWA decides (and says why when it cannot)
  EXPECT_FALSE(d.verdict.checked);
  EXPECT_EQ(d.sac.status, SacStatus::kNotAsked);

  Rig sac(withMode(PlannerMode::kSac));
  sac.planner->setPlan(straightPlan(5.0, 6.0, 5.0, 0.1));
  d = sac.cycle();
  EXPECT_FALSE(d.valid);
  EXPECT_EQ(d.driver, Driver::kStop);
  EXPECT_NE(d.message.find("SAC has no goal"), std::string::npos);
}

TEST(HybridPlannerBadInput, NoCostmapAndDwaWithoutCommand) {
  auto fake = std::make_unique<FakeClassical>();
  HybridPlanner planner(std::move(fake));
  planner.setPlan(straightPlan(0.0, 1.0, 0.0, 0.1));
  const HybridDecision d = planner.compute(kRobot, kStill, 0.0);
  EXPECT_EQ(d.reason, ModeReason::kBadInput);
  EXPECT_NE(d.message.find("no costmap"), std::string::npos);

  Rig rig;
  rig.classical->answer.valid = false;
  rig.classical->answer.cmd = {};
  rig.classical->answer.message = "no valid trajectory";
  const HybridDecision none = rig.cycle();
  EXPECT_FALSE(none.valid);
  EXPECT_EQ(none.driver, Driver::kStop);
  EXPECT_EQ(none.reason, ModeReason::kNoCommand);
  EXPECT_NE(none.message.find("no valid trajectory"), std::string::npos);
}

TEST(HybridPlannerParameters, TimeoutBeyondTheControlPeriodIsReported) {
  HybridParameters p;
  p.sac_timeout = 0.2;  // the fake's period is 0.1 s
  HybridPlanner planner(std::make_unique<FakeClassical>(), p);
  ASSERT_EQ(planner.warnings().size(), 1u);
  EXPECT_NE(planner.warnings()[0].find("control period"), std::string::npos);
  EXPECT_DOUBLE_EQ(planner.parameters().sac_timeout, 0.2);
  p.mode = PlannerMode::kDwa;  // SAC is not asked: nothing to wait for
  EXPECT_TRUE(planner.setParameters(p).empty());
}

TEST(HybridPlannerParameters, OutOfRangeValuesAreClampedAndReported) {
  HybridParameters p;
  p.filter_window = 0;
  HybridPlanner planner(std::make_unique<FakeClassical>(), p);
  ASSERT_EQ(planner.warnings().size(), 1u);
  EXPECT_EQ(planner.parameters().filter_window, 1);
  EXPECT_EQ(planner.filter().state().window, 1);
}

// --- With our DWA as the classical side ---

TEST(HybridPlannerWithDwa, ForcedDwaPublishesExactlyDwasCommand) {
  Grid grid(60, 60, 0.05, -1.5, -1.5);
  const Plan plan = straightPlan(0.0, 1.2, 0.0, 0.05);
  const Footprint footprint{{-0.1, -0.1}, {-0.1, 0.1}, {0.1, 0.1}, {0.1, -0.1}};
  dwa::DwaLocalPlanner bare;
  bare.setCostmap(grid.view);
  bare.setFootprint(footprint);
  bare.setPlan(plan);
  const dwa::CycleResult expected = bare.computeVelocityCommands({0.0, 0.0, 0.0}, {0.1, 0.0, 0.0});
  ASSERT_TRUE(expected.valid) << expected.message;

  HybridPlanner hybrid(std::make_unique<DwaClassicalPlanner>(), withMode(PlannerMode::kDwa));
  hybrid.setCostmap(grid.view);
  hybrid.setFootprint(footprint);
  hybrid.setPlan(plan);
  const HybridDecision d = hybrid.compute({0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, 0.0);
  ASSERT_TRUE(d.valid) << d.message;
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_EQ(d.command.vx, expected.cmd.vx);
  EXPECT_EQ(d.command.vth, expected.cmd.vth);
  EXPECT_EQ(d.dwa.source, "dwa");
  EXPECT_FALSE(d.dwa.trajectory.empty());
  const VelocityLimits limits = hybrid.classical().velocityLimits();
  EXPECT_DOUBLE_EQ(limits.max_vel_x, 0.55);
  EXPECT_DOUBLE_EQ(limits.acc_lim_theta, 3.2);
}

namespace moving {

/// The robot-facing (west) arc of a 0.25 m disc centred at (cx, 3), as the laser marks it on a 5 cm grid.
void markArc(Grid& grid, double cx) {
  for (int i = 0; i < 25; ++i) {
    const double a = -1.2 + 2.4 * i / 24.0;
    grid.set(static_cast<unsigned int>((cx - 0.25 * std::cos(a)) / 0.05),
             static_cast<unsigned int>((3.0 + 0.25 * std::sin(a)) / 0.05), 254);
  }
}

/// A person walking at a robot that DWA drives at 0.5 m/s: (driver, command) of the cycle in which the person
/// has moved on twice.
HybridDecision approach(bool guard, double sac_min_vel_x = HybridParameters{}.sac_min_vel_x) {
  HybridParameters p;
  p.mode = PlannerMode::kDwa;
  p.moving_guard = guard;
  p.sac_min_vel_x = sac_min_vel_x;
  Grid grid(120, 120, 0.05);
  auto fake = std::make_unique<FakeClassical>();
  fake->answer.cmd.vx = 0.5;
  fake->answer.cmd.vth = 0.0;
  HybridPlanner planner(std::move(fake), p);
  planner.setCostmap(grid.view);
  planner.setFootprint({{0.254, 0.215}, {-0.254, 0.215}, {-0.254, -0.215}, {0.254, -0.215}});
  planner.setPlan(straightPlan(1.0, 5.0, 3.0, 0.05));
  const Pose2D robot{1.0, 3.0, 0.0};
  const Velocity2D driving{0.5, 0.0, 0.0};
  EXPECT_EQ(planner.compute(robot, driving, 0.0).driver, Driver::kDwa);
  EXPECT_EQ(planner.compute(robot, driving, 0.2).driver, Driver::kDwa);
  markArc(grid, 2.6);
  const HybridDecision first = planner.compute(robot, driving, 0.4);
  EXPECT_EQ(first.driver, Driver::kDwa);  // new cells count once they are seen moving in two cycles
  EXPECT_EQ(first.moving_guard.moving_cells, 0);
  markArc(grid, 2.3);
  return planner.compute(robot, {0.0, 0.0, 0.0}, 0.6);
}

}  // namespace moving

TEST(HybridPlannerMovingGuard, APersonWalkingAtTheRobotMakesItBackAway) {
  const HybridDecision d = moving::approach(true);
  EXPECT_TRUE(d.valid);
  EXPECT_EQ(d.driver, Driver::kMovingGuard);
  EXPECT_EQ(d.reason, ModeReason::kMovingObstacle);
  EXPECT_TRUE(d.moving_guard.checked);
  EXPECT_GT(d.moving_guard.moving_cells, 0);
  EXPECT_TRUE(d.moving_guard.backed_off);
  EXPECT_DOUBLE_EQ(d.command.vx, -0.2);  // moving_guard_back_speed
  EXPECT_DOUBLE_EQ(d.command.vth, 0.0);
  EXPECT_NE(d.message.find("moving obstacle"), std::string::npos) << d.message;
  EXPECT_STREQ(driverName(d.driver), "moving_guard");
  EXPECT_STREQ(modeReasonName(d.reason), "moving_obstacle");
}

TEST(HybridPlannerMovingGuard, BackingAwayKeepsToTheLinearRangeAndStopsWhereNoReverseIsAllowed) {
  // The fake DWA's min_vel_x is 0, so the range ends at sac_min_vel_x.
  const HybridDecision slow = moving::approach(true, -0.1);
  EXPECT_EQ(slow.driver, Driver::kMovingGuard);
  EXPECT_TRUE(slow.moving_guard.backed_off);
  EXPECT_DOUBLE_EQ(slow.command.vx, -0.1);
  const HybridDecision forward_only = moving::approach(true, 0.0);
  EXPECT_EQ(forward_only.driver, Driver::kMovingGuard);
  EXPECT_FALSE(forward_only.moving_guard.backed_off);
  EXPECT_DOUBLE_EQ(forward_only.command.vx, 0.0);
  EXPECT_DOUBLE_EQ(forward_only.command.vth, 0.0);
}

TEST(HybridPlannerMovingGuard, OnByDefaultAndWhenOffTheCommandPasses) {
  EXPECT_TRUE(HybridParameters{}.moving_guard);
  const HybridDecision d = moving::approach(false);
  EXPECT_EQ(d.driver, Driver::kDwa);
  EXPECT_FALSE(d.moving_guard.checked);
  EXPECT_DOUBLE_EQ(d.command.vx, 0.5);
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
