# move_base with the hybrid local planner on a Jackal-like robot (0.508 x 0.430 m, 2-D LiDAR on
# /scan, odometry on /odom). The planner's DWA block is config/dwa_jackal.yaml and its hybrid
# block config/hybrid.yaml (launch/move_base_hybrid.launch loads them under the planner's name).
base_global_planner: navfn/NavfnROS
controller_frequency: 5.0        # the paper's planner rate
planner_frequency: 0.0           # plan once per goal, as the paper's runs
controller_patience: 5.0
oscillation_timeout: 0.0
recovery_behavior_enabled: true
clearing_rotation_allowed: false

footprint: &footprint [[-0.254, -0.215], [-0.254, 0.215], [0.254, 0.215], [0.254, -0.215]]

global_costmap:
  global_frame: map
  robot_base_frame: base_link
  footprint: *footprint
  footprint_padding: 0.01
  update_frequency: 2.0
  publish_frequency: 1.0
  transform_tolerance: 0.5
  rolling_window: false
  plugins:
    - {name: static_layer, type: "costmap_2d::StaticLayer"}
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
  static_layer: {map_topic: /map, subscribe_to_updates: false}
  obstacle_layer: &obstacles
    observation_sources: scan
    scan: {data_type: LaserScan, topic: /scan, sensor_frame: base_link, marking: true, clearing: true,
           obstacle_range: 2.5, raytrace_range: 3.0, inf_is_valid: true}
    track_unknown_space: false
  inflation_layer: {inflation_radius: 0.55, cost_scaling_factor: 10.0}

local_costmap:
  global_frame: odom
  robot_base_frame: base_link
  footprint: *footprint
  footprint_padding: 0.01
  update_frequency: 5.0
  publish_frequency: 5.0
  transform_tolerance: 0.5
  rolling_window: true
  width: 6.0
  height: 6.0
  resolution: 0.05
  plugins:
    - {name: static_layer, type: "costmap_2d::StaticLayer"}
    - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
    - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
  static_layer: {map_topic: /map, subscribe_to_updates: false}
  obstacle_layer: *obstacles
  inflation_layer: {inflation_radius: 0.55, cost_scaling_factor: 10.0}
