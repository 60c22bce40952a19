// Conversions between Python values and the core's plain types, shared by the DWA and hybrid bindings.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "hybrid_local_planner/costmap_view.h"
#include "hybrid_local_planner/types.h"

namespace hybrid_local_planner {
namespace bindings {

namespace py = pybind11;

/// Kind of value a parameter takes from Python.
enum class ValueKind { kBool, kInt, kDouble };

/// True for Python and numpy booleans.
inline bool isBoolLike(const py::handle& value) {
  return py::isinstance<py::bool_>(value) ||
         std::string(py::str(value.get_type().attr("__name__"))).rfind("bool", 0) == 0;
}

/**
 * Reads one parameter value of the given kind; ValueError naming `what` (e.g. "DWA parameter 'vx_samples'")
 * otherwise. Integers must be integral (a float with an integral value is accepted), numbers must not be bools.
 */
inline double typedValue(const std::string& what, ValueKind kind, const py::handle& value) {
  const bool is_bool = isBoolLike(value);
  switch (kind) {
    case ValueKind::kBool:
      if (!is_bool) {
        throw py::value_error(what + " must be a bool, got " + std::string(py::repr(value)));
      }
      return value.cast<bool>() ? 1.0 : 0.0;
    case ValueKind::kInt: {
      if (!is_bool && PyIndex_Check(value.ptr())) {
        return static_cast<double>(value.cast<long long>());
      }
      if (!is_bool && py::isinstance<py::float_>(value)) {
        const double v = value.cast<double>();
        if (std::isfinite(v) && v == std::floor(v)) {
          return v;
        }
      }
      throw py::value_error(what + " must be an integer, got " + std::string(py::repr(value)));
    }
    case ValueKind::kDouble:
      if (is_bool || !PyNumber_Check(value.ptr())) {
        throw py::value_error(what + " must be a number, got " + std::string(py::repr(value)));
      }
      return value.cast<double>();
  }
  return 0.0;
}

/// Three numbers from a sequence; ValueError naming `what` otherwise.
inline std::array<double, 3> triple(const py::handle& obj, const char* what) {
  std::vector<double> values;
  try {
    values = obj.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw py::value_error(std::string(what) + " must be a sequence of three numbers");
  }
  if (values.size() != 3) {
    throw py::value_error(std::string(what) + " must have three values, got " + std::to_string(values.size()));
  }
  return {values[0], values[1], values[2]};
}

/// (x, y, yaw).
inline Pose2D poseFrom(const py::handle& obj) {
  const auto v = triple(obj, "pose (x, y, yaw)");
  return {v[0], v[1], v[2]};
}

/// (vx, vy, vth).
inline Velocity2D velocityFrom(const py::handle& obj) {
  const auto v = triple(obj, "velocity (vx, vy, vth)");
  return {v[0], v[1], v[2]};
}

/// A plan from an (N, 3) array of [x, y, yaw] rows; an empty array gives an empty plan.
inline Plan planFrom(const py::handle& obj) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array;
  try {
    array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
    array = {};
  }
  if (!array) {
    throw py::value_error("plan must be an array of shape (N, 3) with rows [x, y, yaw]");
  }
  if (array.size() == 0) {
    return {};
  }
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw py::value_error("plan must be an array of shape (N, 3) with rows [x, y, yaw]");
  }
  Plan plan(static_cast<std::size_t>(array.shape(0)));
  auto r = array.unchecked<2>();
  for (py::ssize_t i = 0; i < array.shape(0); ++i) {
    plan[static_cast<std::size_t>(i)] = {r(i, 0), r(i, 1), r(i, 2)};
  }
  return plan;
}

/// A footprint from an (N, 2) array; an empty array gives an empty footprint.
inline Footprint footprintFrom(const py::handle& obj) {
  py::array_t<double, py::array::c_style | py::array::forcecast> array =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!array) {
    throw py::value_error("footprint must be an array of shape (N, 2)");
  }
  Footprint footprint;
  if (array.size() != 0) {
    if (array.ndim() != 2 || array.shape(1) != 2) {
      throw py::value_error("footprint must be an array of shape (N, 2)");
    }
    auto r = array.unchecked<2>();
    for (py::ssize_t i = 0; i < array.shape(0); ++i) {
      footprint.push_back({r(i, 0), r(i, 1)});
    }
  }
  return footprint;
}

/// An (N, 3) array of [x, y, yaw] rows.
inline py::array_t<double> planArray(const Plan& plan) {
  py::array_t<double> out({static_cast<py::ssize_t>(plan.size()), static_cast<py::ssize_t>(3)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    w(static_cast<py::ssize_t>(i), 0) = plan[i].x;
    w(static_cast<py::ssize_t>(i), 1) = plan[i].y;
    w(static_cast<py::ssize_t>(i), 2) = plan[i].yaw;
  }
  return out;
}

/// An (N, 3) array from triples of any element type indexable as p[0], p[1], p[2].
template <typename Triple>
py::array_t<double> tripleArray(const std::vector<Triple>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), static_cast<py::ssize_t>(3)});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      w(static_cast<py::ssize_t>(i), k) = static_cast<double>(points[i][static_cast<std::size_t>(k)]);
    }
  }
  return out;
}

/// (vx, vy, vth).
inline py::tuple velocityTuple(const Velocity2D& v) { return py::make_tuple(v.vx, v.vy, v.vth); }

/// A costmap copied from a numpy array, with a view of the copy.
struct CostmapCells {
  /// The cells, row-major.
  std::vector<std::uint8_t> cells;
  /// View of `cells`.
  CostmapView view;

  /// Copies a (size_y, size_x) uint8 array; ValueError on a bad array, resolution or origin.
  void assign(const py::handle& costs_obj, double resolution, double origin_x, double origin_y) {
    py::array_t<std::uint8_t, py::array::c_style> costs;
    try {
      costs = py::array_t<std::uint8_t, py::array::c_style>::ensure(costs_obj);
    } catch (const py::error_already_set&) {
      costs = {};
    }
    py::array raw = py::array::ensure(costs_obj);
    if (!raw || !raw.dtype().is(py::dtype::of<std::uint8_t>())) {
      throw py::value_error("costmap must be a numpy uint8 array of shape (size_y, size_x)");
    }
    if (!costs || costs.ndim() != 2 || costs.shape(0) == 0 || costs.shape(1) == 0) {
      throw py::value_error("costmap must be a non-empty 2-D uint8 array of shape (size_y, size_x)");
    }
    if (!(std::isfinite(resolution) && resolution > 0.0)) {
      throw py::value_error("costmap resolution must be positive and finite, got " + std::to_string(resolution));
    }
    if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
      throw py::value_error("costmap origin must be finite");
    }
    cells.assign(costs.data(), costs.data() + costs.size());
    view.size_y = static_cast<unsigned int>(costs.shape(0));
    view.size_x = static_cast<unsigned int>(costs.shape(1));
    view.resolution = resolution;
    view.origin_x = origin_x;
    view.origin_y = origin_y;
    view.data = cells.data();
  }
};

/// A copy of a view's cells as a (size_y, size_x) uint8 array.
inline py::array_t<std::uint8_t> costmapArray(const CostmapView& view) {
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(view.size_y), static_cast<py::ssize_t>(view.size_x)});
  if (!view.empty()) {
    std::copy(view.data, view.data + view.cellCount(), out.mutable_data());
  }
  return out;
}

}  // namespace bindings
}  // namespace hybrid_local_planner
