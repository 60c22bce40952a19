# move_base on the nav_sim bridge: move_base's own defaults, the paper's 5 Hz control rate.
# nav_sim's executive (MoveBaseParams) has the same names and defaults.
base_global_planner: navfn/NavfnROS
controller_frequency: 5.0
planner_frequency: 0.0          # plan once per goal, again after each controller failure
planner_patience: 5.0
controller_patience: 15.0
max_planning_retries: -1
oscillation_timeout: 0.0
oscillation_distance: 0.5
recovery_behavior_enabled: true
clearing_rotation_allowed: true
conservative_reset_dist: 3.0
shutdown_costmaps: false
NavfnROS:
  allow_unknown: true
  default_tolerance: 0.0
