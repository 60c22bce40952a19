# Python module dwa_core: bindings of the DWA core. Needs the target hybrid_local_planner_core.
cmake_minimum_required(VERSION 3.16)

find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(dwa_core dwa_core_module.cpp)
target_link_libraries(dwa_core PRIVATE hybrid_local_planner_core)
target_compile_features(dwa_core PRIVATE cxx_std_17)

set(DWA_CORE_PYTHON_OUTPUT_DIR "" CACHE PATH "Directory the dwa_core module is written to (empty: the build tree)")
if(DWA_CORE_PYTHON_OUTPUT_DIR)
  set_target_properties(dwa_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${DWA_CORE_PYTHON_OUTPUT_DIR}")
endif()
