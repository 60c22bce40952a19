# C4, dynamic obstacle crossing the path: the robot drives 9 m straight across an open
# room; a pedestrian crosses its path perpendicularly at 1.2 m/s, timed to meet it.
# Seeds vary the start time, speed and crossing point.
name: C4
description: pedestrian crosses the robot's straight path perpendicularly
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
    waypoints: [[6.5, 1.0], [6.5, 9.5]]
    speed: 1.2
    start_time: 5.0
    jitter: {start_time: 1.0, speed: 0.1, offset: [0.5, 0.0]}
