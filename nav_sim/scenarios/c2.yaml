# C2, unexpected static obstacle on the path: from room I (right pocket of the I) to room X
# (X's lower pocket). A person-sized cut-out (disc, radius 0.25 m) is placed on the global
# path, halfway along it, one second after the plan is made; the map does not know it.
# Odd seeds swap start and goal.
name: C2
description: person-sized static obstacle placed on the global path between rooms I and X
world: unix_maze.yaml
start: [9.0, 4.5, 0.0]
goal: [11.5, 3.5, 1.5708]
swap_start_goal: true
noise: {start_xy: 0.05, start_yaw: 0.05, lidar: 0.01}
sim: {time_limit: 90.0, goal_radius: 0.3}
agents:
  - name: cutout
    radius: 0.25
    place_on_plan: 0.5
    appear_time: 1.0
