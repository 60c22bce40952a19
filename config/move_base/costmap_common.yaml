# Shared by both costmaps: the Jackal-like footprint (0.508 x 0.430 m), the laser as the
# obstacle layer's source, the inflation of nav_sim's scenarios. Matches nav_sim's CostmapParams.
# The corners in nav_sim's order (counter-clockwise from the front left): the footprint check
# rasterises each edge from its first corner to its second, so the order decides edge cells.
footprint: [[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]
footprint_padding: 0.01
robot_base_frame: base_link
transform_tolerance: 0.5
update_frequency: 5.0
publish_frequency: 0.0
resolution: 0.05
obstacle_layer:
  enabled: true
  track_unknown_space: false
  combination_method: 1
  footprint_clearing_enabled: true
  observation_sources: scan
  scan:
    topic: /scan
    sensor_frame: base_link
    data_type: LaserScan
    marking: true
    clearing: true
    obstacle_range: 2.5
    raytrace_range: 3.0
    inf_is_valid: false
    observation_persistence: 0.0
    expected_update_rate: 0.0
inflation_layer:
  enabled: true
  inflation_radius: 0.55
  cost_scaling_factor: 10.0
