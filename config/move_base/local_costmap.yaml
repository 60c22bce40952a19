# Local costmap: a 6 x 6 m rolling window in odom built from the laser alone.
global_frame: odom
rolling_window: true
width: 6.0
height: 6.0
plugins:
  - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
  - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
