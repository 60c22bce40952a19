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
sim: {time_limit: 90.0, goal_radius: 0.3}
agents:
  - name: pedestrian
    radius: 0.25
    waypoints: [[13.0, 5.0], [6.0, 5.0]]
    speed: 1.4
    start_time: 2.0
    jitter: {start_time: 0.5, speed: 0.1, offset: [0.5, 0.1]}
