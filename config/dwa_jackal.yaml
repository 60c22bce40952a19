# DWA parameters for a Jackal-like differential-drive robot (0.508 x 0.430 m, 0.5 m/s).
# Names as DWAPlanner.cfg's: load under ~/DWAPlannerROS/ (move_base or local_planner_harness).
max_vel_trans: 0.5
min_vel_trans: 0.1
max_vel_x: 0.5
min_vel_x: 0.0
max_vel_y: 0.0
min_vel_y: 0.0
max_vel_theta: 1.57
min_vel_theta: 0.3
acc_lim_x: 2.5
acc_lim_y: 0.0
acc_lim_theta: 3.2
xy_goal_tolerance: 0.15
yaw_goal_tolerance: 0.2
sim_time: 1.7
vx_samples: 6
vy_samples: 1
vth_samples: 20
path_distance_bias: 0.6
goal_distance_bias: 0.8
occdist_scale: 0.01
forward_point_distance: 0.325
