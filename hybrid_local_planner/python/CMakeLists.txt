# Python extension module hlp_core: bindings of the DWA and hybrid cores, plus dwa_core.py, the DWA part under
# its first name. Needs the target hybrid_local_planner_core.
cmake_minimum_required(VERSION 3.16)

find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(hlp_core hlp_core_module.cpp dwa_bindings.cpp hybrid_bindings.cpp)
target_link_libraries(hlp_core PRIVATE hybrid_local_planner_core)
target_compile_features(hlp_core PRIVATE cxx_std_17)

set(DWA_CORE_PYTHON_OUTPUT_DIR "" CACHE PATH "Directory the hlp_core module and dwa_core.py are written to (empty: the build tree)")
if(DWA_CORE_PYTHON_OUTPUT_DIR)
  set(HLP_CORE_OUTPUT_DIR "${DWA_CORE_PYTHON_OUTPUT_DIR}")
else()
  set(HLP_CORE_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
endif()
set_target_properties(hlp_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${HLP_CORE_OUTPUT_DIR}")
configure_file(dwa_core.py "${HLP_CORE_OUTPUT_DIR}/dwa_core.py" COPYONLY)
# A dwa_core extension left by an older build would shadow dwa_core.py.
file(GLOB HLP_STALE_DWA_CORE "${HLP_CORE_OUTPUT_DIR}/dwa_core*.so")
if(HLP_STALE_DWA_CORE)
  file(REMOVE ${HLP_STALE_DWA_CORE})
endif()
