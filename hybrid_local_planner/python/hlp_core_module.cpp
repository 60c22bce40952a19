// The extension module hlp_core: the DWA core (hlp_core.dwa) and the hybrid core (hlp_core.hybrid).
#include <pybind11/pybind11.h>

#include "module_parts.h"

namespace py = pybind11;

PYBIND11_MODULE(hlp_core, m) {
  m.doc() = "ROS-free cores of hybrid_local_planner: our DWA (hlp_core.dwa) and the hybrid planner (hlp_core.hybrid).";
  py::module_ dwa = m.def_submodule("dwa", "DWA local planner core");
  hybrid_local_planner::bindings::bindDwa(dwa);
  py::module_ hybrid = m.def_submodule("hybrid", "hybrid planner core");
  hybrid_local_planner::bindings::bindHybrid(hybrid);
  // Importable as `import hlp_core.dwa` / `from hlp_core.hybrid import HybridPlanner`.
  py::module_ sys = py::module_::import("sys");
  sys.attr("modules")["hlp_core.dwa"] = dwa;
  sys.attr("modules")["hlp_core.hybrid"] = hybrid;
  m.attr("DWAPlanner") = dwa.attr("DWAPlanner");
  m.attr("HybridPlanner") = hybrid.attr("HybridPlanner");
}
