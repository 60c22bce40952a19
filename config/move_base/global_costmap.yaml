# Global costmap: the known map (/map from the bridge) plus the laser, inflated.
global_frame: map
rolling_window: false
plugins:
  - {name: static_layer, type: "costmap_2d::StaticLayer"}
  - {name: obstacle_layer, type: "costmap_2d::ObstacleLayer"}
  - {name: inflation_layer, type: "costmap_2d::InflationLayer"}
static_layer:
  map_topic: /map
  subscribe_to_updates: false
  track_unknown_space: true
  trinary_costmap: true
  lethal_cost_threshold: 100
