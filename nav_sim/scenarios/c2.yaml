# C2, unexpected static obstacle on the path: from room I (right pocket of the I) to room X
# (X's lower pocket). A person-sized cut-out (disc, radius 0.25 m) is placed on the global
# path one second after the plan is made; the map does not know it. Odd seeds swap start and
# goal.
#
# Where the cut-out stands: the plan (5.3 m either way) leaves the I's pocket through the 1 m
# gap between the I's bottom serif end (9.5, 2.5) and the X's lower-left arm end (10.5, 2.5),
# runs under that arm end at y = 1.87 and climbs into the X's pocket. The cut-out stands on the
# plan's point nearest to (10.48, 1.87), straight below the arm end; both directions' plans
# pass there (seed 0: (10.480, 1.865), seed 1: (10.480, 1.866)). Free width between the disc and
# the nearest wall: 0.33 m on the arm's side (less than the robot's 0.43 m width: the direct
# line is closed) and 1.62 m on the other, to the south wall, so the robot must go around it on
# the south side and can do so with its centre more than the inflation radius (0.55 m) from
# both the disc and the wall. Rejected placements: halfway along the plan (place_on_plan 0.5)
# puts the disc at (10.03, 2.09), in the mouth of the 1 m gap, with 0.30 m and 0.35 m on its
# sides: every way past is closed and only a detour over the top of the maze remains. At
# place_on_plan 0.3 the disc lands at (9.81, 3.10) from room I (0.57 m and 0.35 m: closed for
# a planner that keeps its inscribed radius off obstacles) and at (10.95, 2.06) from room X.
name: C2
description: person-sized static obstacle placed on the global path between rooms I and X
world: unix_maze.yaml
start: [9.0, 4.5, 0.0]
goal: [11.5, 3.5, 1.5708]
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
agents:
  - name: cutout
    radius: 0.25
    place_on_plan_near: [10.48, 1.87]
    appear_time: 1.0
