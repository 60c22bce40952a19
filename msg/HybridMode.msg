# One control cycle of hybrid_local_planner/HybridPlannerROS or SACPlannerROS, published on
# ~/<name>/mode: who drove, why, and what each part of the cycle saw.

# Stamp of the cycle; frame of the local costmap (the frame of every point below).
Header header

# Planner whose command was published: "dwa", "sac", "stop" (zero velocity, see reason), or
# "moving_guard" (its stop or back-off for a moving obstacle, see message).
string mode
# Configured mode: "hybrid" (the paper's switching), "dwa" or "sac" (forced).
string configured_mode
# Why: "path_clear", "path_blocked", "stuck", "forced_dwa", "forced_sac", "goal_handling",
# "sac_fallback", "guard_replaced", "no_waypoints", "bad_input", "no_command" or "moving_obstacle".
string reason
# The reason in words; names the problem when nothing could be planned.
string message
# False when zero velocity was published because nothing could be planned.
bool valid
# Cycle number, from 1.
uint64 cycle

# Clearance verdicts held by the filter, oldest first (true = blocked).
bool[] blocked_history
# Blocked verdicts over the window size, and the filter's output (fraction >= filter_threshold).
float64 blocked_fraction
bool filter_blocked
# The path counted as blocked for the switch: filter_blocked, or the progress watchdog fired.
bool path_blocked
# This cycle's verdict (checked is false without waypoints) and where the path robot -> waypoints
# first meets a blocking cell: its centre, the distance along the path (m) and its cost
# (all zero when the path is clear).
bool clearance_checked
bool clearance_blocked
geometry_msgs/Point first_blocked_point
float64 first_blocked_distance
uint8 first_blocked_cost
# Waypoints this cycle, their spacing (m), and the index of the one given to SAC (-1: none);
# sac_goal_all_blocked: no waypoint was free, the farthest one was given.
uint32 waypoint_count
float64 waypoint_spacing
int32 sac_goal_index
bool sac_goal_all_blocked
# Progress watchdog: holds the path as blocked, and the time without progress along the plan (s).
bool stuck
float64 time_without_progress

# SAC's answer this cycle: "ok", "not_asked", "late", "failed", "unavailable", "rejected" or
# "non_finite", and the detail.
string sac_status
string sac_message
# From the request to the answer (s), the part of it spent waiting after DWA (s), and the
# inference time the service reported (s).
float64 sac_latency
float64 sac_wait
float64 sac_inference_time
# SAC was to drive but did not this cycle (answer unusable or replaced); cycles with a fallback
# and cycles with an unusable SAC answer since start.
bool fallback
uint64 fallback_count
uint64 sac_failure_count

# DWA's command and status, SAC's command as answered, and the published command.
geometry_msgs/Twist dwa_command
bool dwa_valid
string dwa_message
geometry_msgs/Twist sac_command
geometry_msgs/Twist command
# What the SAC command guard did: clamped to the velocity/acceleration limits, replaced after
# the rollout check, and why.
bool guard_clamped
bool guard_replaced
string guard_reason
