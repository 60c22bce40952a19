#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "hybrid_local_planner/dwa/parameters.h"

namespace hybrid_local_planner {
namespace dwa {
namespace {

TEST(Parameters, DefaultsMatchTheCfg) {
  const DwaParameters p;
  EXPECT_EQ(p.max_vel_trans, 0.55);
  EXPECT_EQ(p.min_vel_trans, 0.1);
  EXPECT_EQ(p.min_vel_y, -0.1);
  EXPECT_EQ(p.acc_lim_theta, 3.2);
  EXPECT_EQ(p.sim_time, 1.7);
  EXPECT_EQ(p.path_distance_bias, 0.6);
  EXPECT_EQ(p.goal_distance_bias, 0.8);
  EXPECT_EQ(p.occdist_scale, 0.01);
  EXPECT_EQ(p.forward_point_distance, 0.325);
  EXPECT_EQ(p.vx_samples, 3);
  EXPECT_EQ(p.vy_samples, 10);
  EXPECT_EQ(p.vth_samples, 20);
  EXPECT_TRUE(p.use_dwa);
  EXPECT_FALSE(p.prune_plan);
  EXPECT_FALSE(p.sum_scores);
  EXPECT_EQ(p.cheat_factor, 1.0);
}

TEST(Parameters, TableCoversEveryCfgName) {
  // 17 generic + 18 DWA-specific (with restore_defaults) + 3 private.
  EXPECT_EQ(parameterDescriptors().size(), 38u);
  ASSERT_NE(findParameter("angular_sim_granularity"), nullptr);
  EXPECT_EQ(findParameter("acc_lim_y")->max, 20.0);
  EXPECT_EQ(findParameter("max_vel_x")->min, -INFINITY);
  EXPECT_EQ(findParameter("no_such_parameter"), nullptr);
}

TEST(Parameters, GetAndSetByName) {
  DwaParameters p;
  setParameter(p, "vth_samples", 7);
  setParameter(p, "use_dwa", 0);
  setParameter(p, "max_vel_x", 0.8);
  EXPECT_EQ(p.vth_samples, 7);
  EXPECT_FALSE(p.use_dwa);
  EXPECT_EQ(getParameter(p, "max_vel_x"), 0.8);
  EXPECT_THROW(setParameter(p, "max_velx", 1.0), std::invalid_argument);
  EXPECT_THROW(getParameter(p, "unknown"), std::invalid_argument);
}

TEST(Parameters, ValidationClampsAndNamesEachValue) {
  DwaParameters p;
  p.acc_lim_x = -1.0;
  p.acc_lim_y = 21.0;
  p.vy_samples = 0;
  p.max_vel_theta = std::nan("");
  p.min_vel_x = -5.0;  // unbounded: unchanged
  const std::vector<std::string> w = validateParameters(p);
  ASSERT_EQ(w.size(), 4u);
  EXPECT_EQ(p.acc_lim_x, 0.0);
  EXPECT_EQ(p.acc_lim_y, 20.0);
  EXPECT_EQ(p.vy_samples, 1);
  EXPECT_EQ(p.max_vel_theta, 1.0);
  EXPECT_EQ(p.min_vel_x, -5.0);
  EXPECT_NE(w[0].find("max_vel_theta"), std::string::npos);
  EXPECT_NE(w[1].find("acc_lim_x"), std::string::npos);
  EXPECT_NE(w[2].find("acc_lim_y"), std::string::npos);
  EXPECT_NE(w[3].find("vy_samples"), std::string::npos);
}

TEST(Parameters, ZeroGranularityIsRefused) {
  DwaParameters p;
  p.sim_granularity = 0.0;
  const std::vector<std::string> w = validateParameters(p);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(p.sim_granularity, 0.025);
  EXPECT_NE(w[0].find("sim_granularity"), std::string::npos);
}

TEST(Parameters, RestoreDefaultsKeepsPrivateParameters) {
  DwaParameters p;
  p.restore_defaults = true;
  p.max_vel_x = 2.0;
  p.cheat_factor = 3.0;
  const std::vector<std::string> w = validateParameters(p);
  EXPECT_EQ(w.size(), 1u);
  EXPECT_EQ(p.max_vel_x, 0.55);
  EXPECT_EQ(p.cheat_factor, 3.0);
  EXPECT_FALSE(p.restore_defaults);
}

TEST(Parameters, CostlySettingsAreKeptWithAWarning) {
  DwaParameters p;
  p.sim_time = 1000.0;  // 0.55 · 1000 / 0.025 = 22000 steps
  p.vth_samples = 5000;  // 3 · 10 · 5000 = 150000 samples
  const std::vector<std::string> w = validateParameters(p);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("22000 simulation steps"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("150000 velocity samples"), std::string::npos) << w[1];
  EXPECT_EQ(p.sim_time, 1000.0);
}

TEST(Parameters, ValidValuesGiveNoWarnings) {
  DwaParameters p;
  EXPECT_TRUE(validateParameters(p).empty());
}

}  // namespace
}  // namespace dwa
}  // namespace hybrid_local_planner
