# An open 14 m x 10 m room with nothing inside: the straight-path pedestrian scenarios.
name: open_room
resolution: 0.05
size: [14.6, 10.6]
origin: [-0.3, -0.3]
walls:
  - {from: [-0.05, -0.05], to: [14.05, -0.05], thickness: 0.1}
  - {from: [-0.05, 10.05], to: [14.05, 10.05], thickness: 0.1}
  - {from: [-0.05, -0.05], to: [-0.05, 10.05], thickness: 0.1}
  - {from: [14.05, -0.05], to: [14.05, 10.05], thickness: 0.1}
