// The parts of the hlp_core extension module, one function per submodule.
#pragma once

#include <pybind11/pybind11.h>

namespace hybrid_local_planner {
namespace bindings {

/// Fills submodule hlp_core.dwa: DWAPlanner and the DWA parameter table.
void bindDwa(pybind11::module_& m);

/// Fills submodule hlp_core.hybrid: HybridPlanner, SacRejected and the hybrid parameter table.
void bindHybrid(pybind11::module_& m);

}  // namespace bindings
}  // namespace hybrid_local_planner
