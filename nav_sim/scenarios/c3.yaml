# C3, dynamic obstacle on the path: the robot drives 9 m straight across an open room; a
# pedestrian starts walking quickly (1.4 m/s) straight at it two seconds later and stops
# on the robot's path. Seeds vary the start time, speed and stop point.
name: C3
description: pedestrian walks quickly straight at the robot on its straight path, then stops
world: open_room.yaml
start: [2.0, 5.0, 0.0]
goal: [11.0, 5.0, 0.0]
swap_start_goal: false
noise: {start_xy: 0.05, start_yaw: 0.05, lidar: 0.01}
# Costmaps and executive of a standard move_base setup for this robot (docs/simulator.md):
# the local costmap a 6 x 6 m rolling window built from the laser alone, the global one the
# known map plus the laser; move_base's defaults (plan once, replan after a controller
# failure, default recoveries).
local_costmap:
  {rolling_window: true, width: 6.0, height: 6.0, resolution: 0.05, use_static_layer: false, use_obstacle_layer: true,
   marking: true, clearing: true, obstacle_range: 2.5, raytrace_range: 3.0, track_unknown_space: false,
   footprint_clearing_enabled: true, inflation_radius: 0.55, cost_scaling_factor: 10.0, footprint_padding: 0.01}
global_costmap:
  {rolling_window: false, resolution: 0.05, use_static_layer: true, use_obstacle_layer: true,
   marking: true, clearing: true, obstacle_range: 2.5, raytrace_range: 3.0, track_unknown_space: false,
   footprint_clearing_enabled: true, inflation_radius: 0.55, cost_scaling_factor: 10.0, footprint_padding: 0.01}
move_base:
  {executive: move_base, planner_frequency: 0.0, planner_patience: 5.0, controller_patience: 15.0,
   max_planning_retries: -1, oscillation_timeout: 0.0, oscillation_distance: 0.5,
   recovery_behavior_enabled: true, clearing_rotation_allowed: true}
sim: {time_limit: 90.0, goal_radius: 0.3}
agents:
  - name: pedestrian
    radius: 0.25
    waypoints: [[13.0, 5.0], [6.0, 5.0]]
    speed: 1.4
    start_time: 2.0
    jitter: {start_time: 0.5, speed: 0.1, offset: [0.5, 0.1]}
