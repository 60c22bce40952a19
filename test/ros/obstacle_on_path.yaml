# rostest scenario: 11 m straight across the open room; a person-sized disc appears on the
# global path 5.5 m ahead one second after the start (the map does not know it). The robot
# sees it after about 6 s, once the SAC service has loaded its model.
name: obstacle_on_path
description: a static disc appears on the straight path across an open room
world: ../../nav_sim/scenarios/open_room.yaml
start: [1.5, 5.0, 0.0]
goal: [12.5, 5.0, 0.0]
swap_start_goal: false
noise: {start_xy: 0.0, start_yaw: 0.0, lidar: 0.0}
sim: {time_limit: 80.0, goal_radius: 0.3}
agents:
  - name: disc
    radius: 0.25
    place_on_plan: 0.5
    appear_time: 1.0
