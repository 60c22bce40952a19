// cfg/HybridPlanner.cfg against the core's parameter table, and the config -> core mapping.
#include <set>
#include <string>
#include <vector>

#include <boost/any.hpp>
#include <gtest/gtest.h>

#include "hybrid_local_planner/hybrid/parameters.h"
#include "hybrid_local_planner/ros/hybrid_parameters_ros.h"

namespace hybrid_local_planner
{
namespace
{
/** The cfg's settings that are the ROS adapter's own, not the core's. */
const std::set<std::string> kRosOnly = { "sac_service", "sac_reconnect_period", "restore_defaults" };

const char* cfgType(hybrid::ParameterType type)
{
  switch (type)
  {
    case hybrid::ParameterType::kDouble:
      return "double";
    case hybrid::ParameterType::kInt:
      return "int";
    case hybrid::ParameterType::kBool:
      return "bool";
    case hybrid::ParameterType::kChoice:
      return "str";
  }
  return "?";
}

HybridPlannerConfig::AbstractParamDescriptionConstPtr cfgParameter(const std::string& name)
{
  for (const auto& description : HybridPlannerConfig::__getParamDescriptions__())
    if (description->name == name)
      return description;
  return nullptr;
}

/** A cfg value as a double (bools 0/1), or a string for str parameters. */
double numberOf(const HybridPlannerConfig& config, const HybridPlannerConfig::AbstractParamDescriptionConstPtr& p)
{
  boost::any value;
  p->getValue(config, value);
  if (p->type == "double")
    return boost::any_cast<double>(value);
  if (p->type == "int")
    return boost::any_cast<int>(value);
  return boost::any_cast<bool>(value) ? 1.0 : 0.0;
}

std::string stringOf(const HybridPlannerConfig& config, const HybridPlannerConfig::AbstractParamDescriptionConstPtr& p)
{
  boost::any value;
  p->getValue(config, value);
  return boost::any_cast<std::string>(value);
}
}  // namespace

TEST(HybridPlannerCfg, HoldsEveryCoreParameterWithItsTypeDefaultAndRange)
{
  const hybrid::HybridParameters defaults;
  const HybridPlannerConfig& cfg_default = HybridPlannerConfig::__getDefault__();
  const HybridPlannerConfig& cfg_min = HybridPlannerConfig::__getMin__();
  const HybridPlannerConfig& cfg_max = HybridPlannerConfig::__getMax__();
  for (const auto& descriptor : hybrid::parameterDescriptors())
  {
    SCOPED_TRACE(descriptor.name);
    const auto p = cfgParameter(descriptor.name);
    ASSERT_TRUE(p) << "missing from cfg/HybridPlanner.cfg";
    EXPECT_EQ(p->type, cfgType(descriptor.type));
    if (descriptor.type == hybrid::ParameterType::kChoice)
    {
      EXPECT_EQ(stringOf(cfg_default, p), hybrid::choiceName(defaults, descriptor.name));
      for (const auto& choice : descriptor.choices)
        EXPECT_NE(p->edit_method.find("'value': '" + choice + "'"), std::string::npos) << choice;
      continue;
    }
    EXPECT_DOUBLE_EQ(numberOf(cfg_default, p), hybrid::getParameter(defaults, descriptor.name));
    if (descriptor.type == hybrid::ParameterType::kBool)
      continue;
    EXPECT_DOUBLE_EQ(numberOf(cfg_min, p), descriptor.min);
    EXPECT_DOUBLE_EQ(numberOf(cfg_max, p), descriptor.max);
  }
}

TEST(HybridPlannerCfg, HasNoOtherParametersThanTheAdapterOwn)
{
  for (const auto& description : HybridPlannerConfig::__getParamDescriptions__())
    EXPECT_TRUE(hybrid::findParameter(description->name) || kRosOnly.count(description->name)) << description->name;
}

TEST(HybridParametersRos, DefaultConfigGivesTheCoreDefaults)
{
  std::vector<std::string> warnings;
  const hybrid::HybridParameters params = toHybridParameters(HybridPlannerConfig::__getDefault__(), warnings);
  EXPECT_TRUE(warnings.empty());
  const hybrid::HybridParameters defaults;
  for (const auto& descriptor : hybrid::parameterDescriptors())
    EXPECT_DOUBLE_EQ(hybrid::getParameter(params, descriptor.name), hybrid::getParameter(defaults, descriptor.name))
        << descriptor.name;
}

TEST(HybridParametersRos, EveryFieldIsCarriedOver)
{
  HybridPlannerConfig config = HybridPlannerConfig::__getMax__();
  config.mode = "sac";
  config.sac_goal_rule = "first_free";  // the default is visible
  config.guard_replacement = "stop";
  config.unknown_is_blocked = config.guard_rollout = config.progress_watchdog = true;
  std::vector<std::string> warnings;
  const hybrid::HybridParameters params = toHybridParameters(config, warnings);
  EXPECT_TRUE(warnings.empty());
  // progress_watchdog is on by default: its off value must be carried too.
  HybridPlannerConfig watchdog_off = config;
  watchdog_off.progress_watchdog = false;
  EXPECT_FALSE(toHybridParameters(watchdog_off, warnings).progress_watchdog);
  EXPECT_EQ(params.mode, hybrid::PlannerMode::kSac);
  EXPECT_EQ(params.sac_goal_rule, hybrid::SacGoalRule::kFirstFree);
  EXPECT_EQ(params.guard_replacement, hybrid::GuardReplacement::kStop);
  for (const auto& descriptor : hybrid::parameterDescriptors())
  {
    if (descriptor.type == hybrid::ParameterType::kBool)
    {
      EXPECT_EQ(hybrid::getParameter(params, descriptor.name), 1.0) << descriptor.name;
    }
    else if (descriptor.type != hybrid::ParameterType::kChoice)
    {
      EXPECT_DOUBLE_EQ(hybrid::getParameter(params, descriptor.name), descriptor.max) << descriptor.name;
    }
  }
}

TEST(HybridParametersRos, UnknownChoiceKeepsTheDefaultAndSaysSo)
{
  HybridPlannerConfig config = HybridPlannerConfig::__getDefault__();
  config.mode = "fastest";
  config.guard_replacement = "brake";
  std::vector<std::string> warnings;
  const hybrid::HybridParameters params = toHybridParameters(config, warnings);
  EXPECT_EQ(params.mode, hybrid::PlannerMode::kHybrid);
  EXPECT_EQ(params.guard_replacement, hybrid::GuardReplacement::kDwa);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "mode 'fastest' is not one of hybrid, dwa, sac; using 'hybrid'");
  EXPECT_NE(warnings[1].find("guard_replacement 'brake'"), std::string::npos) << warnings[1];
}

TEST(HybridParametersRos, OutOfRangeValuesAreClampedWithAWarning)
{
  HybridPlannerConfig config = HybridPlannerConfig::__getDefault__();
  config.filter_threshold = 0.0;
  config.num_waypoints = 500;
  std::vector<std::string> warnings;
  const hybrid::HybridParameters params = toHybridParameters(config, warnings);
  EXPECT_DOUBLE_EQ(params.filter_threshold, 0.01);
  EXPECT_EQ(params.num_waypoints, 64);
  EXPECT_EQ(warnings.size(), 2u);
}
}  // namespace hybrid_local_planner
