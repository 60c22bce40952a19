// Python bindings of the DWA core: submodule hlp_core.dwa (also importable as dwa_core).
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/dwa/local_planner.h"
#include "hybrid_local_planner/dwa/parameters.h"
#include "conversions.h"
#include "module_parts.h"

namespace py = pybind11;
namespace dwa = hybrid_local_planner::dwa;
namespace bindings = hybrid_local_planner::bindings;
using hybrid_local_planner::CostmapView;

namespace {

/// The value kind of a DWA parameter.
bindings::ValueKind kindOf(const dwa::ParameterDescriptor& d) {
  switch (d.type) {
    case dwa::ParameterType::kBool:
      return bindings::ValueKind::kBool;
    case dwa::ParameterType::kInt:
      return bindings::ValueKind::kInt;
    case dwa::ParameterType::kDouble:
      break;
  }
  return bindings::ValueKind::kDouble;
}

dwa::DwaParameters parametersFromDict(const py::dict& values) {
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
    const double v = bindings::typedValue("DWA parameter '" + key + "'", kindOf(*d), item.second);
    if (d->type == dwa::ParameterType::kInt && (v > 2147483647.0 || v < -2147483648.0)) {
      throw py::value_error("DWA parameter '" + key + "' = " + std::string(py::repr(item.second)) +
                            " does not fit a 32-bit integer");
    }
    dwa::setParameter(params, key, v);
  }
  return params;
}

py::dict parametersToDict(const dwa::DwaParameters& params) {
  py::dict out;
  for (const dwa::ParameterDescriptor& d : dwa::parameterDescriptors()) {
    const double v = dwa::getParameter(params, d.name);
    switch (d.type) {
      case dwa::ParameterType::kBool:
        out[d.name] = v != 0.0;
        break;
      case dwa::ParameterType::kInt:
        out[d.name] = static_cast<int>(v);
        break;
      case dwa::ParameterType::kDouble:
        out[d.name] = v;
        break;
    }
  }
  return out;
}

using bindings::planFrom;
using bindings::poseFrom;
using bindings::velocityFrom;
using bindings::velocityTuple;

py::array_t<double> pointsArray(const std::vector<dwa::Float3>& points) { return bindings::tripleArray(points); }

/// Result of DWAPlanner.compute.
struct ComputeResult {
  bool valid = false;
  py::tuple cmd;
  double cost = -7.0;
  py::array_t<double> trajectory;
  std::string message;
  std::string mode;
  std::string stop_rotate_action;
  py::array_t<double> local_plan;
};

/// Result of DWAPlanner.find_best_path.
struct BestPathResult {
  bool valid = false;
  py::tuple cmd;
  double cost = -7.0;
  py::array_t<double> trajectory;
  std::string message;
  py::array_t<double> samples;
  py::array_t<double> sample_commands;
};

/// Result of DWAPlanner.stop_rotate.
struct StopRotateResult {
  bool ok = false;
  py::tuple cmd;
  std::string action;
};

/// Python-facing planner: owns a copy of the costmap cells and a DwaLocalPlanner.
class PyDwaPlanner {
 public:
  PyDwaPlanner(const py::dict& params, double sim_period)
      : planner_(std::make_unique<dwa::DwaLocalPlanner>(parametersFromDict(params), sim_period)) {}

  std::vector<std::string> warnings() const { return planner_->warnings(); }
  py::dict parameters() const { return parametersToDict(planner_->parameters()); }
  double simPeriod() const { return planner_->simPeriod(); }

  void setCostmap(const py::handle& costs_obj, double resolution, double origin_x, double origin_y) {
    costmap_.assign(costs_obj, resolution, origin_x, origin_y);
    planner_->setCostmap(costmap_.view);
  }

  void setFootprint(const py::handle& obj) { planner_->setFootprint(bindings::footprintFrom(obj)); }

  void setPlan(const py::handle& obj) { planner_->setPlan(planFrom(obj)); }

  ComputeResult compute(const py::handle& pose, const py::handle& velocity) {
    const dwa::CycleResult r = planner_->computeVelocityCommands(poseFrom(pose), velocityFrom(velocity));
    ComputeResult out;
    out.valid = r.valid;
    out.cmd = velocityTuple(r.cmd);
    out.cost = r.cost;
    out.trajectory = pointsArray(r.trajectory);
    out.message = r.message;
    out.mode = dwa::controlModeName(r.mode);
    out.stop_rotate_action = r.mode == dwa::ControlMode::kStopRotate ? dwa::stopRotateActionName(r.stop_rotate_action)
                                                                      : "";
    out.local_plan = planArray(r.local_plan);
    return out;
  }

  bool isGoalReached(const py::handle& pose, const py::handle& velocity) {
    return planner_->isGoalReached(poseFrom(pose), velocityFrom(velocity));
  }

  BestPathResult findBestPath(const py::handle& pose_obj, const py::handle& velocity_obj, const py::object& plan_obj,
                              bool all_samples) {
    const dwa::Pose2D pose = poseFrom(pose_obj);
    const dwa::Velocity2D velocity = velocityFrom(velocity_obj);
    dwa::Plan plan = plan_obj.is_none() ? planner_->globalPlan() : planFrom(plan_obj);
    checkLowLevelInputs(pose, velocity, plan);
    if (!plan_obj.is_none()) {
      planner_->setPlan(plan);
    }
    std::vector<dwa::SampleRecord> records;
    planner_->planner().updatePlanAndLocalCosts(pose, plan, footprint());
    const dwa::BestPath best = planner_->planner().findBestPath(pose, velocity, all_samples ? &records : nullptr);
    BestPathResult out;
    out.valid = best.valid;
    out.cmd = velocityTuple(best.cmd);
    out.cost = best.cost;
    out.trajectory = pointsArray(best.points);
    out.message = best.message;
    py::array_t<double> samples({static_cast<py::ssize_t>(records.size()), static_cast<py::ssize_t>(4)});
    py::array_t<double> commands({static_cast<py::ssize_t>(records.size()), static_cast<py::ssize_t>(3)});
    auto ws = samples.mutable_unchecked<2>();
    auto wc = commands.mutable_unchecked<2>();
    for (std::size_t i = 0; i < records.size(); ++i) {
      const auto row = static_cast<py::ssize_t>(i);
      for (int k = 0; k < 3; ++k) {
        ws(row, k) = records[i].sample[static_cast<std::size_t>(k)];
        wc(row, k) = records[i].generated ? records[i].command[static_cast<std::size_t>(k)] : std::nan("");
      }
      ws(row, 3) = records[i].cost;
    }
    out.samples = samples;
    out.sample_commands = commands;
    return out;
  }

  StopRotateResult stopRotate(const py::handle& pose_obj, const py::handle& velocity_obj) {
    const dwa::Pose2D pose = poseFrom(pose_obj);
    const dwa::Velocity2D velocity = velocityFrom(velocity_obj);
    checkLowLevelInputs(pose, velocity, planner_->globalPlan());
    if (planner_->planner().localPlan().empty()) {
      throw py::value_error("stop_rotate needs a prepared cycle: call find_best_path or compute first");
    }
    const dwa::StopRotateCommand c = planner_->stopRotate(pose, velocity);
    return {c.ok, velocityTuple(c.cmd), dwa::stopRotateActionName(c.action)};
  }

  py::tuple timeFindBestPath(const py::handle& pose_obj, const py::handle& velocity_obj, const py::handle& plan_obj,
                             int repeats) {
    if (repeats < 1) {
      throw py::value_error("repeats must be at least 1");
    }
    const dwa::Pose2D pose = poseFrom(pose_obj);
    const dwa::Velocity2D velocity = velocityFrom(velocity_obj);
    const dwa::Plan plan = planFrom(plan_obj);
    checkLowLevelInputs(pose, velocity, plan);
    py::array_t<double> times(repeats);
    auto w = times.mutable_unchecked<1>();
    dwa::BestPath best;
    const dwa::Footprint fp = footprint();
    {
      py::gil_scoped_release release;
      for (int i = 0; i < repeats; ++i) {
        planner_->setPlan(plan);
        const auto start = std::chrono::steady_clock::now();
        planner_->planner().updatePlanAndLocalCosts(pose, plan, fp);
        best = planner_->planner().findBestPath(pose, velocity);
        const auto stop = std::chrono::steady_clock::now();
        w(i) = std::chrono::duration<double, std::micro>(stop - start).count();
      }
    }
    return py::make_tuple(times, best.valid, velocityTuple(best.cmd), best.cost);
  }

 private:
  const dwa::Footprint& footprint() const { return planner_->footprint(); }

  static py::array_t<double> planArray(const dwa::Plan& plan) { return bindings::planArray(plan); }

  void checkLowLevelInputs(const dwa::Pose2D& pose, const dwa::Velocity2D& velocity, const dwa::Plan& plan) const {
    if (planner_->planner().costmap().empty()) {
      throw py::value_error("no costmap has been set: call set_costmap first");
    }
    if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw)) {
      throw py::value_error("pose must be finite");
    }
    if (!std::isfinite(velocity.vx) || !std::isfinite(velocity.vy) || !std::isfinite(velocity.vth)) {
      throw py::value_error("velocity must be finite");
    }
    if (plan.empty()) {
      throw py::value_error("the plan is empty");
    }
    for (const dwa::PlanPose& p : plan) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) {
        throw py::value_error("the plan has a non-finite pose");
      }
    }
    // A plan used as given must be cropped to the costmap, as transformGlobalPlan gives it to findBestPath: a pose
    // far off it would be densified cell by cell over the whole distance.
    const auto& costmap = planner_->planner().costmap();
    const double width = costmap.size_x * costmap.resolution;
    const double height = costmap.size_y * costmap.resolution;
    const double centre_x = costmap.origin_x + 0.5 * width;
    const double centre_y = costmap.origin_y + 0.5 * height;
    const double reach = 10.0 * std::hypot(width, height);
    for (std::size_t i = 0; i < plan.size(); ++i) {
      if (!(std::hypot(plan[i].x - centre_x, plan[i].y - centre_y) <= reach)) {
        throw py::value_error("the plan is not cropped to the costmap: pose " + std::to_string(i) + " lies more than " +
                              std::to_string(reach) + " m from the costmap's centre");
      }
    }
  }

  std::unique_ptr<dwa::DwaLocalPlanner> planner_;
  bindings::CostmapCells costmap_;
};

}  // namespace

namespace hybrid_local_planner {
namespace bindings {

void bindDwa(py::module_& m) {
  m.doc() = "ROS-free DWA local planner core (behaves as ROS noetic dwa_local_planner 1.17.3).";

  m.def(
      "default_parameters", [] { return parametersToDict(dwa::DwaParameters{}); },
      "Every parameter name with its DWAPlanner.cfg default.");
  m.def(
      "parameter_table",
      [] {
        py::list rows;
        const dwa::DwaParameters defaults;
        for (const dwa::ParameterDescriptor& d : dwa::parameterDescriptors()) {
          py::dict row;
          row["name"] = d.name;
          row["type"] = d.type == dwa::ParameterType::kBool  ? "bool"
                        : d.type == dwa::ParameterType::kInt ? "int"
                                                             : "double";
          row["default"] = parametersToDict(defaults)[d.name];
          row["min"] = d.min;
          row["max"] = d.max;
          row["meaning"] = d.meaning;
          rows.append(row);
        }
        return rows;
      },
      "Name, type, default, range and meaning of every parameter.");

  py::class_<ComputeResult>(m, "ComputeResult", "Outcome of one full control cycle.")
      .def_readonly("valid", &ComputeResult::valid, "a command was produced")
      .def_readonly("cmd", &ComputeResult::cmd, "(vx, vy, vth); zeros when not valid")
      .def_readonly("cost", &ComputeResult::cost, "DWA winner's cost; -7 when nothing was valid")
      .def_readonly("trajectory", &ComputeResult::trajectory, "(K, 3) winner's points")
      .def_readonly("message", &ComputeResult::message, "why the cycle failed; empty when valid")
      .def_readonly("mode", &ComputeResult::mode, "'dwa' or 'stop_rotate'")
      .def_readonly("stop_rotate_action", &ComputeResult::stop_rotate_action,
                    "'arrived', 'stopping' or 'rotating' in stop_rotate mode, else ''")
      .def_readonly("local_plan", &ComputeResult::local_plan, "(N, 3) cropped plan the cycle followed");

  py::class_<BestPathResult>(m, "BestPathResult", "Outcome of one findBestPath.")
      .def_readonly("valid", &BestPathResult::valid, "a trajectory with cost >= 0 was found")
      .def_readonly("cmd", &BestPathResult::cmd, "(vx, vy, vth); zeros when not valid")
      .def_readonly("cost", &BestPathResult::cost, "winner's cost; -7 when nothing was valid")
      .def_readonly("trajectory", &BestPathResult::trajectory, "(K, 3) winner's points")
      .def_readonly("message", &BestPathResult::message, "why nothing was valid")
      .def_readonly("samples", &BestPathResult::samples,
                    "(S, 4) [vx, vy, vth, cost] per sample in generation order (all_samples only); cost -1 = rejected")
      .def_readonly("sample_commands", &BestPathResult::sample_commands,
                    "(S, 3) velocity each trajectory commands; NaN rows for rejected samples");

  py::class_<StopRotateResult>(m, "StopRotateResult", "Outcome of one stop/rotate step.")
      .def_readonly("ok", &StopRotateResult::ok, "the command passed its collision check")
      .def_readonly("cmd", &StopRotateResult::cmd, "(vx, vy, vth); zeros when not ok")
      .def_readonly("action", &StopRotateResult::action, "'arrived', 'stopping' or 'rotating'");

  py::class_<PyDwaPlanner>(m, "DWAPlanner", "DWA local planner on a costmap given as a numpy array.")
      .def(py::init<const py::dict&, double>(), py::arg("params") = py::dict(), py::arg("sim_period") = 0.05,
           "params: DWAPlanner.cfg names (+ sum_scores, cheat_factor, latch_xy_goal_tolerance); missing keys take "
           "the defaults, unknown keys raise ValueError, out-of-range values are clamped (see warnings). "
           "sim_period: control period in s.")
      .def_property_readonly("warnings", &PyDwaPlanner::warnings, "messages about clamped parameters")
      .def_property_readonly("parameters", &PyDwaPlanner::parameters, "parameters in use, after clamping")
      .def_property_readonly("sim_period", &PyDwaPlanner::simPeriod, "control period in use (s)")
      .def("set_costmap", &PyDwaPlanner::setCostmap, py::arg("costs"), py::arg("resolution"), py::arg("origin_x"),
           py::arg("origin_y"), "costs: uint8 array (size_y, size_x) indexed [my, mx]; the cells are copied.")
      .def("set_footprint", &PyDwaPlanner::setFootprint, py::arg("footprint"),
           "robot-frame polygon (N, 2), already padded")
      .def("set_plan", &PyDwaPlanner::setPlan, py::arg("plan"),
           "global plan (N, 3) [x, y, yaw] in the costmap frame; clears the xy latch and oscillation flags")
      .def("compute", &PyDwaPlanner::compute, py::arg("pose"), py::arg("velocity"),
           "one full cycle: crop, optional prune, stop/rotate when the goal position is reached, else DWA")
      .def("is_goal_reached", &PyDwaPlanner::isGoalReached, py::arg("pose"), py::arg("velocity"),
           "position (latched or within tolerance), heading within tolerance, and stopped")
      .def("find_best_path", &PyDwaPlanner::findBestPath, py::arg("pose"), py::arg("velocity"),
           py::arg("plan") = py::none(), py::arg("all_samples") = false,
           "one findBestPath on `plan` used as given (set_plan first when given; the stored plan otherwise); the plan must "
           "be cropped to the costmap as transformGlobalPlan gives it (a pose more than 10 costmap diagonals from its "
           "centre is a ValueError)")
      .def("stop_rotate", &PyDwaPlanner::stopRotate, py::arg("pose"), py::arg("velocity"),
           "one stop/rotate step toward the stored plan's goal with the critics as last prepared")
      .def("time_find_best_path", &PyDwaPlanner::timeFindBestPath, py::arg("pose"), py::arg("velocity"),
           py::arg("plan"), py::arg("repeats") = 20,
           "times updatePlanAndLocalCosts + findBestPath in C++ (flags reset before each repeat); returns "
           "(times_us array, valid, cmd, cost) of the last repeat");
}

}  // namespace bindings
}  // namespace hybrid_local_planner
