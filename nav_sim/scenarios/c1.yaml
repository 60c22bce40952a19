# C1, obstacle-free intricate trajectory: from room I (left pocket of the I) to room N
# (N's upper-right triangle) through the 0.85 m doorway over N's right stem, a serpentine
# path with a 180 degree turn. Odd seeds swap start and goal.
name: C1
description: serpentine path from room I to room N through a narrow doorway (180 degree turn)
world: unix_maze.yaml
start: [8.05, 4.5, 3.14159]
goal: [5.9, 4.9, -1.5708]
swap_start_goal: true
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
agents: []
