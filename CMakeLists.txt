cmake_minimum_required(VERSION 3.16)
project(hybrid_local_planner)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)
include(cmake/HlpSanitize.cmake)

set(HLP_ROS_DEPS
  roscpp rospy std_msgs geometry_msgs nav_msgs sensor_msgs
  tf2 tf2_ros tf2_geometry_msgs pluginlib dynamic_reconfigure message_generation)
find_package(catkin REQUIRED COMPONENTS ${HLP_ROS_DEPS})
find_package(Boost REQUIRED COMPONENTS thread)
find_package(tinyxml2 QUIET)
if(NOT TARGET tinyxml2::tinyxml2)
  find_library(TINYXML2_LIBRARY tinyxml2 REQUIRED)
endif()

# ---------------------------------------------------------------------------------------------
# nav_core / costmap_2d: the real packages where installed, the bundled subset otherwise.
# ---------------------------------------------------------------------------------------------
option(HYBRID_LOCAL_PLANNER_FORCE_COMPAT
  "Build against the bundled nav_core/costmap_2d subset even where the real packages exist" OFF)
if(NOT HYBRID_LOCAL_PLANNER_FORCE_COMPAT)
  find_package(nav_core QUIET)
  find_package(costmap_2d QUIET)
endif()
if(nav_core_FOUND AND costmap_2d_FOUND AND NOT HYBRID_LOCAL_PLANNER_FORCE_COMPAT)
  set(HLP_USE_COMPAT OFF)
  set(HLP_NAV_INCLUDE_DIRS ${nav_core_INCLUDE_DIRS} ${costmap_2d_INCLUDE_DIRS})
  set(HLP_NAV_LIBRARIES ${nav_core_LIBRARIES} ${costmap_2d_LIBRARIES})
  set(HLP_EXPORTED_LIBRARIES "")
  message(STATUS "hybrid_local_planner: using the installed nav_core and costmap_2d")
else()
  set(HLP_USE_COMPAT ON)
  set(HLP_NAV_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/hybrid_local_planner/compat/include)
  set(HLP_NAV_LIBRARIES hybrid_local_planner_compat)
  set(HLP_EXPORTED_LIBRARIES hybrid_local_planner_compat)
  message(STATUS "hybrid_local_planner: nav_core/costmap_2d not found, using the bundled compatible subset")
endif()

catkin_python_setup()

# ---------------------------------------------------------------------------------------------
# Interfaces
# ---------------------------------------------------------------------------------------------
add_message_files(FILES HybridMode.msg)
add_service_files(FILES SacCommand.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs nav_msgs)
generate_dynamic_reconfigure_options(cfg/DWAPlanner.cfg cfg/HybridPlanner.cfg)

if(HLP_USE_COMPAT)
  set(HLP_EXPORTED_INCLUDE_DIRS hybrid_local_planner/ros/include hybrid_local_planner/compat/include)
else()
  set(HLP_EXPORTED_INCLUDE_DIRS hybrid_local_planner/ros/include)
endif()
catkin_package(
  INCLUDE_DIRS ${HLP_EXPORTED_INCLUDE_DIRS}
  LIBRARIES hybrid_local_planner hybrid_local_planner_ros ${HLP_EXPORTED_LIBRARIES}
  CATKIN_DEPENDS roscpp rospy std_msgs geometry_msgs nav_msgs sensor_msgs tf2 tf2_ros tf2_geometry_msgs
                 pluginlib dynamic_reconfigure message_runtime
)

# ---------------------------------------------------------------------------------------------
# ROS-free core and its Python module
# ---------------------------------------------------------------------------------------------
add_subdirectory(hybrid_local_planner/core)
# catkin already found Python3 (interpreter only); pybind11 then needs its development part too.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development)
set(DWA_CORE_PYTHON_OUTPUT_DIR "${CATKIN_DEVEL_PREFIX}/${CATKIN_GLOBAL_PYTHON_DESTINATION}" CACHE PATH
  "Directory the hlp_core module and dwa_core.py are written to" FORCE)
add_subdirectory(hybrid_local_planner/python)
install(TARGETS hlp_core LIBRARY DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})
install(FILES hybrid_local_planner/python/dwa_core.py DESTINATION ${CATKIN_GLOBAL_PYTHON_DESTINATION})

include_directories(hybrid_local_planner/ros/include)
# The real costmap_2d headers do not build cleanly under -Wextra: take them as system headers.
include_directories(SYSTEM ${HLP_NAV_INCLUDE_DIRS} ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})

# ---------------------------------------------------------------------------------------------
# Compatibility subset of nav_core / costmap_2d
# ---------------------------------------------------------------------------------------------
if(HLP_USE_COMPAT)
  add_library(hybrid_local_planner_compat
    hybrid_local_planner/compat/src/costmap_2d.cpp
    hybrid_local_planner/compat/src/costmap_2d_ros.cpp
    hybrid_local_planner/compat/src/footprint.cpp
    hybrid_local_planner/compat/src/layered_costmap.cpp)
  target_link_libraries(hybrid_local_planner_compat ${catkin_LIBRARIES} ${Boost_LIBRARIES})
  add_dependencies(hybrid_local_planner_compat ${catkin_EXPORTED_TARGETS})
  install(TARGETS hybrid_local_planner_compat
    ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
    LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
  install(DIRECTORY hybrid_local_planner/compat/include/ DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
endif()

# ---------------------------------------------------------------------------------------------
# ROS adapters and the move_base-like harness
# ---------------------------------------------------------------------------------------------
add_library(hybrid_local_planner_ros
  hybrid_local_planner/ros/src/plugin_discovery.cpp
  hybrid_local_planner/ros/src/local_planner_harness.cpp)
target_link_libraries(hybrid_local_planner_ros ${HLP_NAV_LIBRARIES} ${catkin_LIBRARIES} tinyxml2)
add_dependencies(hybrid_local_planner_ros ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)
if(HLP_USE_COMPAT)
  target_compile_definitions(hybrid_local_planner_ros PRIVATE HYBRID_LOCAL_PLANNER_COMPAT_NAV_CORE)
endif()

# The plugin library named in hybrid_local_planner_plugins.xml.
add_library(hybrid_local_planner
  hybrid_local_planner/ros/src/dwa_planner_ros.cpp
  hybrid_local_planner/ros/src/dwa_parameters_ros.cpp
  hybrid_local_planner/ros/src/local_planner_inputs.cpp
  hybrid_local_planner/ros/src/odometry_subscriber.cpp
  hybrid_local_planner/ros/src/ros_conversions.cpp
  hybrid_local_planner/ros/src/sac_service_client.cpp
  hybrid_local_planner/ros/src/hybrid_parameters_ros.cpp
  hybrid_local_planner/ros/src/hybrid_debug_publisher.cpp
  hybrid_local_planner/ros/src/hybrid_planner_ros.cpp
  hybrid_local_planner/ros/src/sac_planner_ros.cpp
  hybrid_local_planner/ros/src/nav_core_classical_planner.cpp)
target_link_libraries(hybrid_local_planner hybrid_local_planner_core hybrid_local_planner_ros ${HLP_NAV_LIBRARIES} ${catkin_LIBRARIES})
if(HLP_USE_COMPAT)
  target_compile_definitions(hybrid_local_planner PRIVATE HYBRID_LOCAL_PLANNER_COMPAT_NAV_CORE)
endif()
add_dependencies(hybrid_local_planner ${catkin_EXPORTED_TARGETS} ${PROJECT_NAME}_generate_messages_cpp ${PROJECT_NAME}_gencfg)

# ProbePlanner: a diagnostic plugin whose command reports what it was given (plan size, cost
# under the robot, footprint size, yaw); the harness rostests use it, and it helps check the
# wiring of move_base or the harness on a robot.
add_library(hybrid_local_planner_test_plugins test/ros/probe_planner.cpp)
target_link_libraries(hybrid_local_planner_test_plugins ${HLP_NAV_LIBRARIES} ${catkin_LIBRARIES})

# The hybrid cycle benchmark (run it through bench/bench_hybrid_cycle.py).
add_executable(bench_hybrid_cycle bench/bench_hybrid_cycle.cpp)
target_link_libraries(bench_hybrid_cycle hybrid_local_planner ${catkin_LIBRARIES})

add_executable(local_planner_harness hybrid_local_planner/ros/src/local_planner_harness_node.cpp)
target_link_libraries(local_planner_harness hybrid_local_planner_ros ${catkin_LIBRARIES})

install(TARGETS hybrid_local_planner hybrid_local_planner_ros hybrid_local_planner_test_plugins local_planner_harness
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch config rviz DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION} OPTIONAL)
install(FILES hybrid_local_planner_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(FILES test/ros/test_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/test/ros)
catkin_install_python(PROGRAMS scripts/check_dwa_reference scripts/nav_sim scripts/nav_sim_bridge
  scripts/evaluate_sac scripts/sac_service_node
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# ---------------------------------------------------------------------------------------------
# Tests (gtest and rostest here; pytest runs through tools/run_tests.sh)
# ---------------------------------------------------------------------------------------------
if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(Threads REQUIRED)

  if(HLP_USE_COMPAT)
    catkin_add_gtest(test_compat
      test/compat/test_costmap_2d.cpp
      test/compat/test_footprint.cpp)
    target_link_libraries(test_compat hybrid_local_planner_compat ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  endif()

  file(GLOB HLP_CORE_TEST_SOURCES CONFIGURE_DEPENDS test/core/*.cpp)
  catkin_add_gtest(test_dwa_core ${HLP_CORE_TEST_SOURCES})
  target_link_libraries(test_dwa_core hybrid_local_planner_core ${GTEST_MAIN_LIBRARIES})

  file(GLOB HLP_HYBRID_TEST_SOURCES CONFIGURE_DEPENDS test/hybrid/*.cpp)
  catkin_add_gtest(test_hybrid_core ${HLP_HYBRID_TEST_SOURCES})
  target_link_libraries(test_hybrid_core hybrid_local_planner_core ${GTEST_MAIN_LIBRARIES} Threads::Threads)

  catkin_add_gtest(test_plugin_discovery test/ros/test_plugin_discovery.cpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_plugin_discovery hybrid_local_planner_ros ${catkin_LIBRARIES})

  add_dependencies(tests hybrid_local_planner_test_plugins local_planner_harness hybrid_local_planner hlp_core)

  add_rostest(test/ros/harness_unknown_plugin.test)
  add_rostest(test/ros/nav_sim_bridge.test)
  add_rostest(test/ros/sac_service.test)
  catkin_add_gtest(test_hybrid_parameters_ros test/ros/test_hybrid_parameters_ros.cpp)
  target_link_libraries(test_hybrid_parameters_ros hybrid_local_planner ${catkin_LIBRARIES} ${GTEST_MAIN_LIBRARIES})
  add_rostest_gtest(test_sac_service_client test/ros/sac_service_client.test test/ros/test_sac_service_client.cpp)
  target_link_libraries(test_sac_service_client hybrid_local_planner ${catkin_LIBRARIES})
  add_rostest(test/ros/sac_faults.test)
  if(HLP_USE_COMPAT)
    # These feed the local costmap raw-cost grids on a topic, which only the bundled
    # Costmap2DROS reads; the real one builds its grid from layer plugins.
    add_rostest(test/ros/harness.test)
    add_rostest(test/ros/harness_bad_input.test)
    add_rostest(test/ros/harness_input_wait.test)
    add_rostest(test/ros/dwa_drives_to_goal.test)
    add_rostest(test/ros/dwa_bad_input.test)
    add_rostest(test/ros/hybrid_switching.test)
    add_rostest(test/ros/hybrid_sac_killed.test)
    add_rostest(test/ros/hybrid_slow_sac.test)
    add_rostest(test/ros/hybrid_bad_input.test)
    add_rostest(test/ros/sac_planner.test)
    add_rostest(test/ros/hybrid_wraps_plugin.test)
    add_rostest_gtest(test_hybrid_planner_ros test/ros/hybrid_planner_ros.test test/ros/test_hybrid_planner_ros.cpp)
    target_link_libraries(test_hybrid_planner_ros hybrid_local_planner ${catkin_LIBRARIES})
    add_rostest(test/ros/dwa_faults.test)
    add_rostest(test/ros/hybrid_faults.test)
    add_rostest(test/ros/hybrid_sac_faults.test)
    # Bags of test/bags/ (tools/record_test_bags.py) played into the hybrid planner in the harness.
    add_rostest(test/ros/bag_playback_c2_obstacle.test)
    add_rostest(test/ros/bag_playback_c3_pedestrian.test)
    add_rostest(test/ros/bag_playback_barn_world.test)
    # The same playback with the real move_base needs the navigation stack: not registered here, and
    # listed by tools/run_tests.sh as not run (never as passed) from this file.
    file(WRITE ${PROJECT_BINARY_DIR}/tests_not_run.txt
      "test/ros/bag_playback_move_base.test: needs the real move_base; this build uses the bundled nav_core/costmap_2d subset\n")
    message(STATUS "hybrid_local_planner: test/ros/bag_playback_move_base.test not registered: it needs the real move_base")
  else()
    # A bag played into the real move_base (navfn, costmap_2d from the bag's scans) with the hybrid planner.
    file(REMOVE ${PROJECT_BINARY_DIR}/tests_not_run.txt)
    add_rostest(test/ros/bag_playback_move_base.test)
  endif()
endif()
