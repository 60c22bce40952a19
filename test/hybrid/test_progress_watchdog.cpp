#include <gtest/gtest.h>

#include <cmath>

#include "hybrid_local_planner/hybrid/progress_watchdog.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

ProgressWatchdog watchdog(bool enabled = true) {
  ProgressWatchdog w;
  w.configure(enabled, 5.0, 0.2);
  return w;
}

TEST(ProgressWatchdog, FiresAfterStuckTimeoutWithoutProgress) {
  ProgressWatchdog w = watchdog();
  EXPECT_FALSE(w.update(0.0, 10.0, true).stuck);
  EXPECT_FALSE(w.update(4.9, 10.0, true).stuck);
  EXPECT_NEAR(w.state().time_without_progress, 4.9, 1e-12);
  const WatchdogState& s = w.update(5.0, 10.0, true);
  EXPECT_TRUE(s.stuck);
  EXPECT_EQ(s.triggers, 1);
}

TEST(ProgressWatchdog, ProgressKeepsItQuietAndReleasesIt) {
  ProgressWatchdog w = watchdog();
  w.update(0.0, 10.0, true);
  // 0.1 m per 2 s: progress of 0.2 m every 4 s keeps restarting the timer.
  for (int i = 1; i <= 10; ++i) {
    EXPECT_FALSE(w.update(2.0 * i, 10.0 - 0.1 * i, true).stuck) << i;
  }
  ProgressWatchdog stuck = watchdog();
  stuck.update(0.0, 10.0, true);
  ASSERT_TRUE(stuck.update(5.0, 10.0, true).stuck);
  EXPECT_TRUE(stuck.update(5.5, 9.85, true).stuck);  // 0.15 m: not yet
  EXPECT_FALSE(stuck.update(6.0, 9.75, true).stuck);  // 0.25 m: progress resumed
  EXPECT_EQ(stuck.state().triggers, 1);
}

TEST(ProgressWatchdog, SacWithoutProgressGivesDwaAnotherTurn) {
  ProgressWatchdog w = watchdog();
  w.update(0.0, 10.0, true);
  ASSERT_TRUE(w.update(5.0, 10.0, true).stuck);
  EXPECT_TRUE(w.update(9.9, 10.0, true).stuck);
  EXPECT_FALSE(w.update(10.0, 10.0, true).stuck);
  EXPECT_TRUE(w.update(15.0, 10.0, true).stuck);
  EXPECT_EQ(w.state().triggers, 2);
}

TEST(ProgressWatchdog, BackAndForthIsNoProgress) {
  ProgressWatchdog w = watchdog();
  w.update(0.0, 10.0, true);
  bool fired = false;
  for (int i = 1; i <= 100 && !fired; ++i) {
    fired = w.update(0.1 * i, i % 2 == 0 ? 10.0 : 9.7, true).stuck;
  }
  EXPECT_TRUE(fired);
}

TEST(ProgressWatchdog, AReplanIsNotProgressNorRegress) {
  ProgressWatchdog w = watchdog();
  w.update(0.0, 10.0, true);
  w.notePlanChanged();
  w.update(1.0, 4.0, true);  // a shorter plan: the jump does not count
  EXPECT_NEAR(w.state().progress_since_mark, 0.0, 1e-12);
  EXPECT_TRUE(w.update(5.0, 4.0, true).stuck);
  ProgressWatchdog longer = watchdog();
  longer.update(0.0, 10.0, true);
  longer.notePlanChanged();
  longer.update(1.0, 14.0, true);  // a detour: no regress either
  EXPECT_FALSE(longer.update(3.0, 13.75, true).stuck);
  EXPECT_NEAR(longer.state().time_without_progress, 0.0, 1e-12);
}

TEST(ProgressWatchdog, NotCountingRestartsTheTimer) {
  ProgressWatchdog w = watchdog();
  w.update(0.0, 10.0, true);
  w.update(4.0, 10.0, true);
  w.update(4.5, 10.0, false);  // SAC drives for the filter, or the goal is being approached
  EXPECT_FALSE(w.update(9.0, 10.0, true).stuck);
  EXPECT_TRUE(w.update(9.5, 10.0, true).stuck);
}

TEST(ProgressWatchdog, DisabledOrNonFiniteDoesNothing) {
  ProgressWatchdog off = watchdog(false);
  off.update(0.0, 10.0, true);
  EXPECT_FALSE(off.update(100.0, 10.0, true).stuck);
  ProgressWatchdog w = watchdog();
  w.update(0.0, 10.0, true);
  EXPECT_FALSE(w.update(NAN, 10.0, true).stuck);
  EXPECT_FALSE(w.update(6.0, NAN, true).stuck);
  EXPECT_TRUE(w.update(6.0, 10.0, true).stuck);
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
