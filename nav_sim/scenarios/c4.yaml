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
sim: {time_limit: 90.0, goal_radius: 0.3}
agents:
  - name: pedestrian
    radius: 0.25
    waypoints: [[6.5, 1.0], [6.5, 9.5]]
    speed: 1.2
    start_time: 5.0
    jitter: {start_time: 1.0, speed: 0.1, offset: [0.5, 0.0]}
