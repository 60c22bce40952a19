#include "hybrid_local_planner/hybrid/parameters.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hybrid_local_planner {
namespace hybrid {
namespace {

/// Where a parameter lives inside HybridParameters: exactly one accessor is set.
struct ParameterSlot {
  ParameterDescriptor descriptor;
  double HybridParameters::*as_double = nullptr;
  int HybridParameters::*as_int = nullptr;
  bool HybridParameters::*as_bool = nullptr;
  /// Choice parameters are enums: read and written as their index.
  double (*get_choice)(const HybridParameters&) = nullptr;
  void (*set_choice)(HybridParameters&, int) = nullptr;
};

ParameterSlot doubleSlot(const char* name, const char* group, double lo, double hi, double HybridParameters::*member,
                         const char* meaning) {
  ParameterSlot slot{{name, ParameterType::kDouble, lo, hi, {}, group, meaning}};
  slot.as_double = member;
  return slot;
}

ParameterSlot intSlot(const char* name, const char* group, int lo, int hi, int HybridParameters::*member,
                      const char* meaning) {
  ParameterSlot slot{{name, ParameterType::kInt, static_cast<double>(lo), static_cast<double>(hi), {}, group, meaning}};
  slot.as_int = member;
  return slot;
}

ParameterSlot boolSlot(const char* name, const char* group, bool HybridParameters::*member, const char* meaning) {
  ParameterSlot slot{{name, ParameterType::kBool, 0.0, 1.0, {}, group, meaning}};
  slot.as_bool = member;
  return slot;
}

ParameterSlot choiceSlot(const char* name, const char* group, std::vector<std::string> choices,
                         double (*get)(const HybridParameters&), void (*set)(HybridParameters&, int),
                         const char* meaning) {
  const double top = static_cast<double>(choices.size()) - 1.0;
  ParameterSlot slot{{name, ParameterType::kChoice, 0.0, top, std::move(choices), group, meaning}};
  slot.get_choice = get;
  slot.set_choice = set;
  return slot;
}

const std::vector<ParameterSlot>& slots() {
  using P = HybridParameters;
  static const std::vector<ParameterSlot> table = {
      choiceSlot(
          "mode", "mode", {"hybrid", "dwa", "sac"}, [](const P& p) { return static_cast<double>(p.mode); },
          [](P& p, int i) { p.mode = static_cast<PlannerMode>(i); },
          "who may drive: hybrid (switch on the filtered clearance), dwa or sac (forced)"),
      intSlot("num_waypoints", "waypoints", 1, 64, &P::num_waypoints, "number of waypoints taken from the plan"),
      doubleSlot("waypoint_spacing", "waypoints", 0.0, 10.0, &P::waypoint_spacing,
                 "arc length between waypoints (m); 0: local window radius / num_waypoints"),
      intSlot("clearance_cost_threshold", "clearance", 1, 254, &P::clearance_cost_threshold,
              "a traced cell with at least this cost blocks the path (253: inscribed)"),
      boolSlot("unknown_is_blocked", "clearance", &P::unknown_is_blocked,
               "unknown cells (255) block the path and cannot hold the SAC goal"),
      intSlot("filter_window", "filter", 1, 100, &P::filter_window, "number of recent clearance verdicts kept (n)"),
      doubleSlot("filter_threshold", "filter", 0.01, 1.0, &P::filter_threshold,
                 "blocked fraction of the window at which the path counts as blocked (tau)"),
      choiceSlot(
          "sac_goal_rule", "sac", {"first_free", "first_free_after_blocked", "visible"},
          [](const P& p) { return static_cast<double>(p.sac_goal_rule); },
          [](P& p, int i) { p.sac_goal_rule = static_cast<SacGoalRule>(i); },
          "SAC goal: first free waypoint, first free waypoint beyond the blocked stretch, or the farthest "
          "waypoint in the robot's line of sight"),
      doubleSlot("sac_goal_approach_distance", "sac", 0.0, 10.0, &P::sac_goal_approach_distance,
                 "rule visible on a blocked path with nothing seen beyond it: aim before the blocked cell while it "
                 "is farther than this (m), beyond it when closer"),
      doubleSlot("sac_goal_max_distance", "sac", 0.0, 10.0, &P::sac_goal_max_distance,
                 "rule visible: waypoints farther than this from the robot (m) do not count as seen; 0: no limit"),
      doubleSlot("sac_timeout", "sac", 0.001, 10.0, &P::sac_timeout,
                 "time from the start of the cycle until which the SAC answer is awaited (s)"),
      doubleSlot("sac_min_vel_x", "guard", -2.0, 0.0, &P::sac_min_vel_x,
                 "smallest linear speed SAC may command (m/s); negative lets SAC back up even where DWA's "
                 "min_vel_x is 0"),
      boolSlot("guard_rollout", "guard", &P::guard_rollout,
               "simulate SAC's command over guard_horizon and replace it when it enters a blocked cell"),
      doubleSlot("guard_horizon", "guard", 0.05, 5.0, &P::guard_horizon, "horizon of the rollout check (s)"),
      choiceSlot(
          "guard_replacement", "guard", {"dwa", "stop"},
          [](const P& p) { return static_cast<double>(p.guard_replacement); },
          [](P& p, int i) { p.guard_replacement = static_cast<GuardReplacement>(i); },
          "what replaces a SAC command that fails the rollout check: DWA's command or a stop"),
      boolSlot("moving_guard", "moving_guard", &P::moving_guard,
               "replace a command that comes within reach of a moving obstacle by a stop or a back-off"),
      doubleSlot("moving_guard_history", "moving_guard", 0.15, 2.0, &P::moving_guard_history,
                 "age of the earlier costmap the current one is compared with (s)"),
      doubleSlot("moving_guard_min_shift", "moving_guard", 0.0, 1.0, &P::moving_guard_min_shift,
                 "a moving cell lies at least this far from every cell lethal in the earlier costmap (m)"),
      doubleSlot("moving_guard_sensing_range", "moving_guard", 0.1, 20.0, &P::moving_guard_sensing_range,
                 "cells farther than this from the earlier robot pose never move (m)"),
      doubleSlot("moving_guard_obstacle_speed", "moving_guard", 0.0, 5.0, &P::moving_guard_obstacle_speed,
                 "speed a moving obstacle is assumed to have (m/s)"),
      doubleSlot("moving_guard_anticipation", "moving_guard", 0.0, 3.0, &P::moving_guard_anticipation,
                 "time added to every moment of the braking path (s)"),
      boolSlot("moving_guard_back_off", "moving_guard", &P::moving_guard_back_off,
               "back away when even braking at once stays within a moving obstacle's reach"),
      doubleSlot("moving_guard_back_speed", "moving_guard", 0.01, 2.0, &P::moving_guard_back_speed,
                 "speed of backing away (m/s), at most -min(min_vel_x, sac_min_vel_x)"),
      boolSlot("moving_guard_advance", "moving_guard", &P::moving_guard_advance,
               "a moving cell counts only when it moved on from the previous cycle's moving cells"),
      boolSlot("progress_watchdog", "watchdog", &P::progress_watchdog,
               "let SAC drive when DWA makes no progress along the plan for stuck_timeout"),
      doubleSlot("stuck_timeout", "watchdog", 0.5, 120.0, &P::stuck_timeout,
                 "time without progress after which the watchdog lets SAC drive (s)"),
      doubleSlot("progress_distance", "watchdog", 0.01, 5.0, &P::progress_distance,
                 "decrease of the remaining plan length that counts as progress (m)"),
  };
  return table;
}

const ParameterSlot& slotFor(const std::string& name) {
  for (const ParameterSlot& slot : slots()) {
    if (slot.descriptor.name == name) {
      return slot;
    }
  }
  throw std::invalid_argument("unknown hybrid parameter '" + name + "'");
}

std::string formatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

const std::vector<ParameterDescriptor>& parameterDescriptors() {
  static const std::vector<ParameterDescriptor> descriptors = [] {
    std::vector<ParameterDescriptor> out;
    for (const ParameterSlot& slot : slots()) {
      out.push_back(slot.descriptor);
    }
    return out;
  }();
  return descriptors;
}

const ParameterDescriptor* findParameter(const std::string& name) {
  for (const ParameterDescriptor& d : parameterDescriptors()) {
    if (d.name == name) {
      return &d;
    }
  }
  return nullptr;
}

double getParameter(const HybridParameters& params, const std::string& name) {
  const ParameterSlot& slot = slotFor(name);
  if (slot.as_double != nullptr) {
    return params.*slot.as_double;
  }
  if (slot.as_int != nullptr) {
    return params.*slot.as_int;
  }
  if (slot.as_bool != nullptr) {
    return params.*slot.as_bool ? 1.0 : 0.0;
  }
  return slot.get_choice(params);
}

void setParameter(HybridParameters& params, const std::string& name, double value) {
  const ParameterSlot& slot = slotFor(name);
  if (slot.as_double != nullptr) {
    params.*slot.as_double = value;
  } else if (slot.as_int != nullptr) {
    // Out-of-int values saturate, so that validateParameters sees and clamps them.
    const double bounded = std::isnan(value) ? slot.descriptor.min : std::fmax(-2147483647.0, std::fmin(2147483647.0, value));
    params.*slot.as_int = static_cast<int>(bounded);
  } else if (slot.as_bool != nullptr) {
    params.*slot.as_bool = value != 0.0;
  } else {
    const double bounded = std::isnan(value) ? -1.0 : std::fmax(-1.0, std::fmin(1000.0, value));
    slot.set_choice(params, static_cast<int>(bounded));
  }
}

int choiceIndex(const ParameterDescriptor& descriptor, const std::string& choice) {
  for (std::size_t i = 0; i < descriptor.choices.size(); ++i) {
    if (descriptor.choices[i] == choice) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

std::string choiceName(const HybridParameters& params, const std::string& name) {
  const ParameterSlot& slot = slotFor(name);
  if (slot.get_choice == nullptr) {
    throw std::invalid_argument("hybrid parameter '" + name + "' is not a choice");
  }
  const int index = static_cast<int>(slot.get_choice(params));
  if (index < 0 || index >= static_cast<int>(slot.descriptor.choices.size())) {
    return "invalid(" + std::to_string(index) + ")";
  }
  return slot.descriptor.choices[static_cast<std::size_t>(index)];
}

std::vector<std::string> validateParameters(HybridParameters& params) {
  std::vector<std::string> warnings;
  const HybridParameters defaults;
  for (const ParameterSlot& slot : slots()) {
    const ParameterDescriptor& d = slot.descriptor;
    if (slot.as_double != nullptr) {
      double& value = params.*slot.as_double;
      if (std::isnan(value)) {
        value = defaults.*slot.as_double;
        warnings.push_back("hybrid parameter " + d.name + " is NaN; using the default " + formatNumber(value));
      } else if (value < d.min || value > d.max) {
        const double clamped = value < d.min ? d.min : d.max;
        warnings.push_back("hybrid parameter " + d.name + " = " + formatNumber(value) + " is outside [" +
                           formatNumber(d.min) + ", " + formatNumber(d.max) + "]; clamped to " + formatNumber(clamped));
        value = clamped;
      }
    } else if (slot.as_int != nullptr) {
      int& value = params.*slot.as_int;
      if (value < d.min || value > d.max) {
        const int clamped = static_cast<int>(value < d.min ? d.min : d.max);
        warnings.push_back("hybrid parameter " + d.name + " = " + std::to_string(value) + " is outside [" +
                           formatNumber(d.min) + ", " + formatNumber(d.max) + "]; clamped to " +
                           std::to_string(clamped));
        value = clamped;
      }
    } else if (slot.get_choice != nullptr) {
      const int index = static_cast<int>(slot.get_choice(params));
      if (index < 0 || index >= static_cast<int>(d.choices.size())) {
        slot.set_choice(params, static_cast<int>(slot.get_choice(defaults)));
        warnings.push_back("hybrid parameter " + d.name + " has no choice number " + std::to_string(index) +
                           "; using the default " + choiceName(params, d.name));
      }
    }
  }
  return warnings;
}

const char* plannerModeName(PlannerMode mode) {
  switch (mode) {
    case PlannerMode::kHybrid:
      return "hybrid";
    case PlannerMode::kDwa:
      return "dwa";
    case PlannerMode::kSac:
      return "sac";
  }
  return "unknown";
}

const char* sacGoalRuleName(SacGoalRule rule) {
  switch (rule) {
    case SacGoalRule::kFirstFree:
      return "first_free";
    case SacGoalRule::kFirstFreeAfterBlocked:
      return "first_free_after_blocked";
    case SacGoalRule::kVisible:
      return "visible";
  }
  return "unknown";
}

const char* guardReplacementName(GuardReplacement replacement) {
  return replacement == GuardReplacement::kDwa ? "dwa" : "stop";
}

}  // namespace hybrid
}  // namespace hybrid_local_planner
