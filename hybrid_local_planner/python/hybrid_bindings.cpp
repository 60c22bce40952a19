// Python bindings of the hybrid core: submodule hlp_core.hybrid.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "conversions.h"
#include "hybrid_local_planner/dwa/parameters.h"
#include "hybrid_local_planner/hybrid/hybrid_planner.h"
#include "hybrid_local_planner/hybrid/parameters.h"
#include "module_parts.h"

namespace py = pybind11;

namespace hybrid_local_planner {
namespace bindings {
namespace {

namespace hy = hybrid_local_planner::hybrid;

/// The exception class a SAC callable raises to refuse a request (status "rejected"); set when the module loads.
PyObject* sac_rejected_type = nullptr;

py::object valueOf(const hy::HybridParameters& params, const hy::ParameterDescriptor& d) {
  const double v = hy::getParameter(params, d.name);
  switch (d.type) {
    case hy::ParameterType::kBool:
      return py::bool_(v != 0.0);
    case hy::ParameterType::kInt:
      return py::int_(static_cast<int>(v));
    case hy::ParameterType::kDouble:
      return py::float_(v);
    case hy::ParameterType::kChoice:
      return py::str(hy::choiceName(params, d.name));
  }
  return py::none();
}

py::dict hybridParametersToDict(const hy::HybridParameters& params) {
  py::dict out;
  for (const hy::ParameterDescriptor& d : hy::parameterDescriptors()) {
    out[py::str(d.name)] = valueOf(params, d);
  }
  return out;
}

/// Applies the keys of `values` on top of `params`; ValueError for unknown keys and values of the wrong type.
void applyHybridParameters(hy::HybridParameters& params, const py::dict& values) {
  for (const auto& item : values) {
    if (!py::isinstance<py::str>(item.first)) {
      throw py::value_error("hybrid parameter names must be strings, got " + std::string(py::repr(item.first)));
    }
    const std::string key = item.first.cast<std::string>();
    const hy::ParameterDescriptor* d = hy::findParameter(key);
    if (d == nullptr) {
      throw py::value_error("unknown hybrid parameter '" + key + "'");
    }
    const std::string what = "hybrid parameter '" + key + "'";
    double v = 0.0;
    switch (d->type) {
      case hy::ParameterType::kBool:
        v = typedValue(what, ValueKind::kBool, item.second);
        break;
      case hy::ParameterType::kInt:
        v = typedValue(what, ValueKind::kInt, item.second);
        if (v > 2147483647.0 || v < -2147483648.0) {
          throw py::value_error(what + " = " + std::string(py::repr(item.second)) + " does not fit a 32-bit integer");
        }
        break;
      case hy::ParameterType::kDouble:
        v = typedValue(what, ValueKind::kDouble, item.second);
        break;
      case hy::ParameterType::kChoice: {
        std::string choices;
        for (const std::string& c : d->choices) {
          choices += (choices.empty() ? "" : ", ") + c;
        }
        if (!py::isinstance<py::str>(item.second)) {
          throw py::value_error(what + " must be one of " + choices + ", got " + std::string(py::repr(item.second)));
        }
        const int index = hy::choiceIndex(*d, item.second.cast<std::string>());
        if (index < 0) {
          throw py::value_error(what + " must be one of " + choices + ", got " + std::string(py::repr(item.second)));
        }
        v = index;
        break;
      }
    }
    hy::setParameter(params, key, v);
  }
}

/// DWA parameters from a dict, as the DWA binding reads them.
dwa::DwaParameters dwaParametersFromDict(const py::dict& values) {
  dwa::DwaParameters params;
  for (const auto& item : values) {
    if (!py::isinstance<py::str>(item.first)) {
      throw py::value_error("DWA parameter names must be strings, got " + std::string(py::repr(item.first)));
    }
    const std::string key = item.first.cast<std::string>();
    const dwa::ParameterDescriptor* d = dwa::findParameter(key);
    if (d == nullptr) {
      throw py::value_error("unknown DWA parameter '" + key + "'");
    }
    const ValueKind kind = d->type == dwa::ParameterType::kBool  ? ValueKind::kBool
                           : d->type == dwa::ParameterType::kInt ? ValueKind::kInt
                                                                 : ValueKind::kDouble;
    const double v = typedValue("DWA parameter '" + key + "'", kind, item.second);
    if (kind == ValueKind::kInt && (v > 2147483647.0 || v < -2147483648.0)) {
      throw py::value_error("DWA parameter '" + key + "' = " + std::string(py::repr(item.second)) +
                            " does not fit a 32-bit integer");
    }
    dwa::setParameter(params, key, v);
  }
  return params;
}

py::dict dwaParametersToDict(const dwa::DwaParameters& params) {
  py::dict out;
  for (const dwa::ParameterDescriptor& d : dwa::parameterDescriptors()) {
    const double v = dwa::getParameter(params, d.name);
    if (d.type == dwa::ParameterType::kBool) {
      out[d.name] = v != 0.0;
    } else if (d.type == dwa::ParameterType::kInt) {
      out[d.name] = static_cast<int>(v);
    } else {
      out[d.name] = v;
    }
  }
  return out;
}

/**
 * A SAC source over a Python callable: called in submit() (the start of the cycle) with the request as a dict;
 * it returns (linear, angular) or raises. Its wall time is reported as the inference time; the planner's own
 * deadline check then decides whether the answer counts (an answer later than sac_timeout is late).
 */
class CallableSacSource : public hy::SacCommandSource {
 public:
  explicit CallableSacSource(py::object callable) : callable_(std::move(callable)) {}

  void submit(const hy::SacRequest& request) override {
    reply_ = hy::SacReply{};
    py::dict arg;
    arg["costmap"] = costmapArray(request.costmap);
    arg["resolution"] = request.costmap.resolution;
    arg["origin_x"] = request.costmap.origin_x;
    arg["origin_y"] = request.costmap.origin_y;
    arg["pose"] = py::make_tuple(request.pose.x, request.pose.y, request.pose.yaw);
    arg["velocity"] = velocityTuple(request.velocity);
    arg["goal"] = py::make_tuple(request.goal_x, request.goal_y);
    arg["sequence"] = request.sequence;
    const auto start = std::chrono::steady_clock::now();
    try {
      py::object answer = callable_(arg);
      std::vector<double> values;
      try {
        values = answer.cast<std::vector<double>>();
      } catch (const py::cast_error&) {
        values.clear();
      }
      if (values.size() != 2) {
        reply_.status = hy::SacStatus::kFailed;
        reply_.message = "the SAC callable must return (linear, angular), got " + std::string(py::repr(answer));
      } else {
        reply_.status = hy::SacStatus::kOk;
        reply_.linear = values[0];
        reply_.angular = values[1];
      }
    } catch (py::error_already_set& e) {
      const bool rejected = sac_rejected_type != nullptr && e.matches(sac_rejected_type);
      reply_.status = rejected ? hy::SacStatus::kRejected : hy::SacStatus::kFailed;
      reply_.message = std::string(rejected ? "SAC rejected the request: " : "the SAC callable raised: ") +
                       std::string(py::str(e.value()));
      if (!rejected) {
        reply_.message = "the SAC callable raised " + std::string(py::str(e.type().attr("__name__"))) + ": " +
                         std::string(py::str(e.value()));
      }
    }
    reply_.inference_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  hy::SacReply await(hy::SacClock::time_point /*deadline*/) override { return reply_; }

 private:
  py::object callable_;
  hy::SacReply reply_;
};

py::dict verdictDict(const hy::ClearanceVerdict& v) {
  py::dict out;
  out["checked"] = v.checked;
  out["blocked"] = v.blocked;
  py::array_t<double> path({static_cast<py::ssize_t>(v.path.size()), static_cast<py::ssize_t>(2)});
  auto w = path.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.path.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = v.path[i].x;
    w(static_cast<py::ssize_t>(i), 1) = v.path[i].y;
  }
  out["path"] = path;
  out["path_length"] = v.path_length;
  out["first_blocked"] = v.blocked ? py::object(py::make_tuple(v.first_blocked.x, v.first_blocked.y)) : py::none();
  out["blocked_distance"] = v.blocked ? py::object(py::float_(v.blocked_distance)) : py::none();
  out["blocked_stretch_end"] = v.blocked ? py::object(py::float_(v.blocked_stretch_end)) : py::none();
  out["blocked_cost"] = v.blocked ? py::object(py::int_(v.blocked_cost)) : py::none();
  out["blocked_segment"] = v.blocked ? py::object(py::int_(v.blocked_segment)) : py::none();
  out["cells_traced"] = v.cells_traced;
  return out;
}

py::dict decisionDict(const hy::HybridDecision& d) {
  py::dict out;
  out["cycle"] = d.cycle;
  out["time"] = d.time;
  out["valid"] = d.valid;
  out["command"] = velocityTuple(d.command);
  out["driver"] = hy::driverName(d.driver);
  out["reason"] = hy::modeReasonName(d.reason);
  out["message"] = d.message;
  out["mode"] = hy::plannerModeName(d.mode);

  py::array_t<double> waypoints({static_cast<py::ssize_t>(d.waypoints.points.size()), static_cast<py::ssize_t>(3)});
  auto w = waypoints.mutable_unchecked<2>();
  for (std::size_t i = 0; i < d.waypoints.points.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = d.waypoints.points[i].x;
    w(static_cast<py::ssize_t>(i), 1) = d.waypoints.points[i].y;
    w(static_cast<py::ssize_t>(i), 2) = d.waypoints.points[i].yaw;
  }
  out["waypoints"] = waypoints;
  out["waypoint_end"] = hy::waypointEndName(d.waypoints.end);
  out["waypoint_spacing"] = d.waypoints.spacing;
  out["waypoints_message"] = d.waypoints.message;
  out["remaining_plan_length"] = d.waypoints.remaining_plan_length;
  out["verdict"] = verdictDict(d.verdict);

  py::dict filter;
  py::list history;
  for (bool b : d.filter.history) {
    history.append(b);
  }
  filter["history"] = history;
  filter["window"] = d.filter.window;
  filter["threshold"] = d.filter.threshold;
  filter["blocked_fraction"] = d.filter.blocked_fraction;
  filter["blocked"] = d.filter.blocked;
  out["filter"] = filter;

  py::dict watchdog;
  watchdog["enabled"] = d.watchdog.enabled;
  watchdog["stuck"] = d.watchdog.stuck;
  watchdog["time_without_progress"] = d.watchdog.time_without_progress;
  watchdog["progress_since_mark"] = d.watchdog.progress_since_mark;
  watchdog["triggers"] = d.watchdog.triggers;
  out["watchdog"] = watchdog;
  out["path_blocked"] = d.path_blocked;

  py::dict goal;
  goal["valid"] = d.sac_goal.valid;
  goal["index"] = d.sac_goal.waypoint_index;
  goal["x"] = d.sac_goal.x;
  goal["y"] = d.sac_goal.y;
  goal["all_blocked"] = d.sac_goal.all_blocked;
  goal["reason"] = d.sac_goal.reason;
  out["sac_goal"] = goal;

  py::dict dwa_side;
  dwa_side["valid"] = d.dwa.valid;
  dwa_side["command"] = velocityTuple(d.dwa.cmd);
  dwa_side["message"] = d.dwa.message;
  dwa_side["goal_handling"] = d.dwa.goal_handling;
  dwa_side["source"] = d.dwa.source;
  dwa_side["local_plan"] = planArray(d.dwa.local_plan);
  std::vector<std::array<double, 3>> trajectory;
  for (const Pose2D& p : d.dwa.trajectory) {
    trajectory.push_back({p.x, p.y, p.yaw});
  }
  dwa_side["trajectory"] = tripleArray(trajectory);
  out["dwa"] = dwa_side;

  py::dict sac;
  sac["requested"] = d.sac.requested;
  sac["status"] = hy::sacStatusName(d.sac.status);
  sac["message"] = d.sac.message;
  sac["raw"] = py::make_tuple(d.sac.raw.vx, d.sac.raw.vth);
  sac["command"] = velocityTuple(d.sac.guard.command);
  sac["clamped"] = d.sac.guard.clamped;
  sac["rollout_checked"] = d.sac.guard.rollout_checked;
  sac["replaced"] = d.sac.guard.replaced;
  sac["collision_time"] = d.sac.guard.replaced ? py::object(py::float_(d.sac.guard.collision_time)) : py::none();
  sac["guard_reason"] = d.sac.guard.reason;
  sac["latency_s"] = d.sac.latency_s;
  sac["wait_s"] = d.sac.wait_s;
  sac["inference_time_s"] = d.sac.inference_time_s;
  sac["outage_started"] = d.sac.outage_started;
  sac["outage_ended"] = d.sac.outage_ended;
  out["sac"] = sac;

  py::dict moving;
  moving["checked"] = d.moving_guard.checked;
  moving["moving_cells"] = d.moving_guard.moving_cells;
  moving["gap"] = d.moving_guard.gap >= 0.0 ? py::object(py::float_(d.moving_guard.gap)) : py::none();
  moving["replaced"] = d.moving_guard.replaced;
  moving["backed_off"] = d.moving_guard.backed_off;
  moving["reach_time"] = d.moving_guard.replaced ? py::object(py::float_(d.moving_guard.reach_time)) : py::none();
  moving["reason"] = d.moving_guard.reason;
  out["moving_guard"] = moving;

  out["fallback"] = d.fallback;
  out["fallback_count"] = d.fallback_count;
  out["sac_failure_count"] = d.sac_failure_count;
  return out;
}

/// Python-facing hybrid planner: owns a copy of the costmap cells, our DWA as the classical side, and the SAC
/// callable.
class PyHybridPlanner {
 public:
  PyHybridPlanner(const py::dict& params, const py::dict& dwa_params, double sim_period, const py::object& sac) {
    hy::HybridParameters hybrid_params;
    applyHybridParameters(hybrid_params, params);
    auto classical = std::make_unique<hy::DwaClassicalPlanner>(dwaParametersFromDict(dwa_params), sim_period);
    dwa_ = classical.get();
    planner_ = std::make_unique<hy::HybridPlanner>(std::move(classical), hybrid_params);
    setSacSource(sac);
  }

  std::vector<std::string> warnings() const {
    std::vector<std::string> out = dwa_->dwa().warnings();
    out.insert(out.end(), planner_->warnings().begin(), planner_->warnings().end());
    return out;
  }

  py::dict parameters() const { return hybridParametersToDict(planner_->parameters()); }
  py::dict dwaParameters() const { return dwaParametersToDict(dwa_->dwa().parameters()); }
  double simPeriod() const { return dwa_->controlPeriod(); }
  std::uint64_t fallbackCount() const { return planner_->fallbackCount(); }

  std::vector<std::string> setParameters(const py::dict& values) {
    hy::HybridParameters params = planner_->parameters();
    applyHybridParameters(params, values);
    return planner_->setParameters(params);
  }

  void setSacSource(const py::object& sac) {
    if (sac.is_none()) {
      planner_->setSacSource(nullptr);
      return;
    }
    if (!PyCallable_Check(sac.ptr())) {
      throw py::type_error("sac must be a callable taking the request dict and returning (linear, angular), or None");
    }
    planner_->setSacSource(std::make_shared<CallableSacSource>(sac));
  }

  void setCostmap(const py::handle& costs, double resolution, double origin_x, double origin_y) {
    costmap_.assign(costs, resolution, origin_x, origin_y);
    planner_->setCostmap(costmap_.view);
  }

  void setFootprint(const py::handle& footprint) { planner_->setFootprint(footprintFrom(footprint)); }
  void setPlan(const py::handle& plan) { planner_->setPlan(planFrom(plan)); }
  void updatePlan(const py::handle& plan) { planner_->updatePlan(planFrom(plan)); }

  py::dict compute(const py::handle& pose, const py::handle& velocity, double now) {
    return decisionDict(planner_->compute(poseFrom(pose), velocityFrom(velocity), now));
  }

  bool isGoalReached(const py::handle& pose, const py::handle& velocity) {
    return planner_->isGoalReached(poseFrom(pose), velocityFrom(velocity));
  }

 private:
  CostmapCells costmap_;
  hy::DwaClassicalPlanner* dwa_ = nullptr;
  std::unique_ptr<hy::HybridPlanner> planner_;
};

py::list hybridParameterTable() {
  py::list rows;
  const hy::HybridParameters defaults;
  for (const hy::ParameterDescriptor& d : hy::parameterDescriptors()) {
    py::dict row;
    row["name"] = d.name;
    row["type"] = d.type == hy::ParameterType::kBool     ? "bool"
                  : d.type == hy::ParameterType::kInt    ? "int"
                  : d.type == hy::ParameterType::kDouble ? "double"
                                                         : "choice";
    row["default"] = valueOf(defaults, d);
    row["min"] = d.type == hy::ParameterType::kChoice ? py::object(py::none()) : py::object(py::float_(d.min));
    row["max"] = d.type == hy::ParameterType::kChoice ? py::object(py::none()) : py::object(py::float_(d.max));
    row["choices"] = d.choices;
    row["group"] = d.group;
    row["meaning"] = d.meaning;
    rows.append(row);
  }
  return rows;
}

}  // namespace

void bindHybrid(py::module_& m) {
  m.doc() = "ROS-free hybrid local planner core: DWA and SAC side by side, switching on the filtered clearance.";
  // A plain Python exception class; the reference is the module's, held for the life of the process.
  sac_rejected_type = PyErr_NewExceptionWithDoc("hlp_core.hybrid.SacRejected",
                                                "Raised by a SAC callable to refuse a request (status rejected).",
                                                PyExc_Exception, nullptr);
  if (sac_rejected_type == nullptr) {
    throw py::error_already_set();
  }
  m.attr("SacRejected") = py::reinterpret_borrow<py::object>(sac_rejected_type);

  m.def(
      "default_parameters", [] { return hybridParametersToDict(hy::HybridParameters{}); },
      "Every hybrid parameter name with its default (choices as their names).");
  m.def("parameter_table", &hybridParameterTable,
        "Name, type, default, range (None for choices), choices, group and meaning of every hybrid parameter.");
  m.def(
      "default_waypoint_spacing",
      [](unsigned int size_x, unsigned int size_y, double resolution, int num_waypoints) {
        CostmapView view;
        view.size_x = size_x;
        view.size_y = size_y;
        view.resolution = resolution;
        return hy::defaultWaypointSpacing(view, num_waypoints);
      },
      py::arg("size_x"), py::arg("size_y"), py::arg("resolution"), py::arg("num_waypoints") = 8,
      "Spacing used when waypoint_spacing is 0: half the larger costmap side / num_waypoints (m).");

  py::class_<PyHybridPlanner>(m, "HybridPlanner",
                              "The hybrid planner on a costmap given as a numpy array, with our DWA as the classical "
                              "side and SAC answered by a Python callable.")
      .def(py::init<const py::dict&, const py::dict&, double, const py::object&>(), py::arg("params") = py::dict(),
           py::arg("dwa_params") = py::dict(), py::arg("sim_period") = 0.05, py::arg("sac") = py::none(),
           "params: hybrid parameters (see parameter_table; choices as names); dwa_params: DWAPlanner.cfg names as "
           "for DWAPlanner; missing keys take the defaults, unknown keys and wrong types raise ValueError, "
           "out-of-range values are clamped (see warnings). sim_period: control period (s). sac: callable "
           "sac(request) -> (linear, angular), or None (SAC unavailable).")
      .def_property_readonly("warnings", &PyHybridPlanner::warnings, "messages about clamped DWA and hybrid values")
      .def_property_readonly("parameters", &PyHybridPlanner::parameters, "hybrid parameters in use")
      .def_property_readonly("dwa_parameters", &PyHybridPlanner::dwaParameters, "DWA parameters in use")
      .def_property_readonly("sim_period", &PyHybridPlanner::simPeriod, "control period in use (s)")
      .def_property_readonly("fallback_count", &PyHybridPlanner::fallbackCount,
                             "cycles in which SAC should have driven but did not")
      .def("set_parameters", &PyHybridPlanner::setParameters, py::arg("params"),
           "changes the given hybrid parameters (the filter and watchdog restart); returns the warnings")
      .def("set_sac", &PyHybridPlanner::setSacSource, py::arg("sac"), "replaces the SAC callable (None: no SAC)")
      .def("set_costmap", &PyHybridPlanner::setCostmap, py::arg("costs"), py::arg("resolution"), py::arg("origin_x"),
           py::arg("origin_y"), "costs: uint8 array (size_y, size_x) indexed [my, mx]; the cells are copied.")
      .def("set_footprint", &PyHybridPlanner::setFootprint, py::arg("footprint"),
           "robot-frame polygon (N, 2), already padded")
      .def("set_plan", &PyHybridPlanner::setPlan, py::arg("plan"),
           "new global plan (N, 3) [x, y, yaw] in the costmap frame; a changed goal restarts the filter")
      .def("update_plan", &PyHybridPlanner::updatePlan, py::arg("plan"),
           "the current plan re-expressed in the costmap frame; nothing is reset")
      .def("compute", &PyHybridPlanner::compute, py::arg("pose"), py::arg("velocity"), py::arg("now"),
           "one cycle at time `now` (s); returns the whole decision as a dict")
      .def("is_goal_reached", &PyHybridPlanner::isGoalReached, py::arg("pose"), py::arg("velocity"),
           "the DWA rule: position (latched or within tolerance), heading within tolerance, and stopped");
}

}  // namespace bindings
}  // namespace hybrid_local_planner
