cmake_minimum_required(VERSION 3.16)
project(hybrid_local_planner_core LANGUAGES CXX)

# PROJECT_IS_TOP_LEVEL exists from CMake 3.21; derive it for older versions.
if(NOT DEFINED PROJECT_IS_TOP_LEVEL)
  if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(PROJECT_IS_TOP_LEVEL TRUE)
  else()
    set(PROJECT_IS_TOP_LEVEL FALSE)
  endif()
endif()

include(${CMAKE_CURRENT_LIST_DIR}/../../cmake/HlpSanitize.cmake)

# Without a build type: Release when standalone; when included, at least -O2 for this library.
set(HLP_CORE_FORCE_O2 FALSE)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  if(PROJECT_IS_TOP_LEVEL)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  else()
    set(HLP_CORE_FORCE_O2 TRUE)
  endif()
endif()

add_library(hybrid_local_planner_core STATIC
  src/geometry/angles.cpp
  src/geometry/cycle_inputs.cpp
  src/dwa/dwa_planner.cpp
  src/dwa/local_planner.cpp
  src/dwa/map_grid.cpp
  src/dwa/map_grid_critic.cpp
  src/dwa/obstacle_critic.cpp
  src/dwa/oscillation_critic.cpp
  src/dwa/parameters.cpp
  src/geometry/plan_utils.cpp
  src/dwa/scored_sampling_planner.cpp
  src/dwa/stop_rotate_controller.cpp
  src/dwa/trajectory_generator.cpp
  src/dwa/twirling_critic.cpp
  src/dwa/velocity_samples.cpp
  src/hybrid/blocked_filter.cpp
  src/hybrid/classical_planner.cpp
  src/hybrid/clearance.cpp
  src/hybrid/hybrid_planner.cpp
  src/hybrid/moving_guard.cpp
  src/hybrid/parameters.cpp
  src/hybrid/progress_watchdog.cpp
  src/hybrid/sac_command.cpp
  src/hybrid/sac_goal.cpp
  src/hybrid/sac_guard.cpp
  src/hybrid/waypoints.cpp
)
target_include_directories(hybrid_local_planner_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(hybrid_local_planner_core PUBLIC cxx_std_17)
set_target_properties(hybrid_local_planner_core PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_EXTENSIONS OFF)
target_compile_options(hybrid_local_planner_core PRIVATE -Wall -Wextra $<$<CONFIG:Release>:-O2>)
if(HLP_CORE_FORCE_O2)
  target_compile_options(hybrid_local_planner_core PRIVATE -O2)
endif()

if(PROJECT_IS_TOP_LEVEL)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB DWA_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../../test/core/*.cpp)
  add_executable(test_dwa_core ${DWA_CORE_TEST_SOURCES})
  target_link_libraries(test_dwa_core PRIVATE hybrid_local_planner_core GTest::gtest_main)
  include(GoogleTest)
  gtest_discover_tests(test_dwa_core)
  find_package(Threads REQUIRED)
  file(GLOB HYBRID_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../../test/hybrid/*.cpp)
  add_executable(test_hybrid_core ${HYBRID_CORE_TEST_SOURCES})
  target_link_libraries(test_hybrid_core PRIVATE hybrid_local_planner_core GTest::gtest_main Threads::Threads)
  gtest_discover_tests(test_hybrid_core)

  add_subdirectory(../python ${CMAKE_CURRENT_BINARY_DIR}/python)
endif()
