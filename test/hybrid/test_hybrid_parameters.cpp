#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hybrid_local_planner/hybrid/parameters.h"

namespace hybrid_local_planner {
namespace hybrid {
namespace {

TEST(HybridParameters, DefaultsAreTheSeedsAndInRange) {
  HybridParameters p;
  EXPECT_EQ(p.mode, PlannerMode::kHybrid);
  EXPECT_EQ(p.num_waypoints, 8);
  EXPECT_EQ(p.clearance_cost_threshold, 253);
  EXPECT_FALSE(p.unknown_is_blocked);
  EXPECT_EQ(p.filter_window, 3);
  EXPECT_DOUBLE_EQ(p.filter_threshold, 1.0);
  EXPECT_EQ(p.sac_goal_rule, SacGoalRule::kVisible);
  EXPECT_TRUE(p.moving_guard);
  EXPECT_TRUE(p.progress_watchdog);
  EXPECT_TRUE(validateParameters(p).empty());
}

TEST(HybridParameters, TableCoversEveryFieldByName) {
  const HybridParameters defaults;
  HybridParameters p;
  for (const ParameterDescriptor& d : parameterDescriptors()) {
    ASSERT_EQ(findParameter(d.name), &d);
    EXPECT_FALSE(d.meaning.empty()) << d.name;
    EXPECT_FALSE(d.group.empty()) << d.name;
    // Write a non-default in-range value and read it back.
    const double value = d.type == ParameterType::kBool ? 1.0 - getParameter(defaults, d.name) : d.max;
    setParameter(p, d.name, value);
    EXPECT_DOUBLE_EQ(getParameter(p, d.name), value) << d.name;
  }
  EXPECT_EQ(parameterDescriptors().size(), 27u);
  EXPECT_EQ(findParameter("no_such_parameter"), nullptr);
  EXPECT_THROW(getParameter(p, "no_such_parameter"), std::invalid_argument);
  EXPECT_THROW(setParameter(p, "no_such_parameter", 1.0), std::invalid_argument);
}

TEST(HybridParameters, ChoicesByName) {
  const ParameterDescriptor* mode = findParameter("mode");
  ASSERT_NE(mode, nullptr);
  EXPECT_EQ(mode->type, ParameterType::kChoice);
  EXPECT_EQ(choiceIndex(*mode, "sac"), 2);
  EXPECT_EQ(choiceIndex(*mode, "teb"), -1);
  HybridParameters p;
  setParameter(p, "sac_goal_rule", choiceIndex(*findParameter("sac_goal_rule"), "first_free_after_blocked"));
  EXPECT_EQ(p.sac_goal_rule, SacGoalRule::kFirstFreeAfterBlocked);
  EXPECT_EQ(choiceName(p, "sac_goal_rule"), "first_free_after_blocked");
  setParameter(p, "sac_goal_rule", choiceIndex(*findParameter("sac_goal_rule"), "visible"));
  EXPECT_EQ(p.sac_goal_rule, SacGoalRule::kVisible);
  EXPECT_EQ(choiceName(p, "sac_goal_rule"), "visible");
  EXPECT_EQ(choiceName(p, "guard_replacement"), "dwa");
  EXPECT_THROW(choiceName(p, "num_waypoints"), std::invalid_argument);
}

TEST(HybridParameters, OutOfRangeIsClampedWithAWarningNamingIt) {
  HybridParameters p;
  p.num_waypoints = 0;
  p.filter_threshold = 1.5;
  p.sac_timeout = NAN;
  p.clearance_cost_threshold = 300;
  setParameter(p, "mode", 7.0);
  const std::vector<std::string> warnings = validateParameters(p);
  ASSERT_EQ(warnings.size(), 5u);
  EXPECT_EQ(p.num_waypoints, 1);
  EXPECT_DOUBLE_EQ(p.filter_threshold, 1.0);
  EXPECT_DOUBLE_EQ(p.sac_timeout, HybridParameters{}.sac_timeout);
  EXPECT_EQ(p.clearance_cost_threshold, 254);
  EXPECT_EQ(p.mode, PlannerMode::kHybrid);
  EXPECT_NE(warnings[0].find("mode"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("num_waypoints"), std::string::npos) << warnings[1];
}

}  // namespace
}  // namespace hybrid
}  // namespace hybrid_local_planner
