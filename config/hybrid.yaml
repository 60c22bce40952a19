# The hybrid's own parameters (cfg/HybridPlanner.cfg), at their defaults. Load under
# ~/<planner name>/hybrid/ (e.g. move_base/HybridPlannerROS/hybrid); the DWA parameters stay
# one level up, under ~/<planner name>/, as DWAPlannerROS's.
# mode: hybrid                  # hybrid | dwa | sac (SACPlannerROS ignores it: always sac)
num_waypoints: 8
waypoint_spacing: 0.0           # 0: local window radius / num_waypoints (0.375 m on a 6 x 6 m costmap)
clearance_cost_threshold: 253   # inscribed
unknown_is_blocked: false
filter_window: 3                # n
filter_threshold: 1.0           # tau: all of the last n verdicts blocked
sac_goal_rule: visible          # first_free | first_free_after_blocked | visible
sac_goal_approach_distance: 1.0  # m; rule visible only
sac_goal_max_distance: 0.5       # m; rule visible only (0: no limit)
sac_timeout: 0.025              # s from the start of the cycle
sac_service: /sac_planner_service/sac_command
sac_reconnect_period: 0.5       # s between look-ups of a missing service
sac_min_vel_x: -0.2             # m/s; SAC may back up (0: never)
guard_rollout: false
guard_horizon: 1.0
guard_replacement: dwa          # dwa | stop
moving_guard: true              # stop or back off for obstacles that move (docs/hybrid.md)
moving_guard_history: 0.4       # s
moving_guard_min_shift: 0.15    # m
moving_guard_sensing_range: 2.4  # m; the obstacle layer's obstacle_range less a margin
moving_guard_obstacle_speed: 1.5  # m/s
moving_guard_anticipation: 0.6  # s
moving_guard_back_off: true
moving_guard_back_speed: 0.2    # m/s; at most -min(min_vel_x, sac_min_vel_x)
moving_guard_advance: true
progress_watchdog: true
stuck_timeout: 5.0
progress_distance: 0.2
