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
sim: {time_limit: 90.0, goal_radius: 0.3}
agents: []
