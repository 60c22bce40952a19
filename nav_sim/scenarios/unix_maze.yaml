# The UNIX maze room: walls forming the letters U, N, I and X inside a 14 m x 7.4 m room.
# Letters stand from y = 2.5 to y = 6.5; 0.85 m separate their tops from the north wall
# (the doorway over N's right stem), 2.45 m their feet from the south wall.
# Rooms: "room I" = the pockets on either side of I's stem, between its serifs;
# "room N" = N's upper-right triangle (open to the north); "room X" = X's lower pocket
# (open to the south).
name: unix_maze
resolution: 0.05
size: [14.6, 8.0]
origin: [-0.3, -0.3]
walls:
  # outer walls
  - {from: [-0.05, -0.05], to: [14.05, -0.05], thickness: 0.1}
  - {from: [-0.05, 7.45], to: [14.05, 7.45], thickness: 0.1}
  - {from: [-0.05, -0.05], to: [-0.05, 7.45], thickness: 0.1}
  - {from: [14.05, -0.05], to: [14.05, 7.45], thickness: 0.1}
  # U
  - {from: [1.0, 6.5], to: [1.0, 2.5], thickness: 0.1}
  - {from: [1.0, 2.5], to: [3.0, 2.5], thickness: 0.1}
  - {from: [3.0, 2.5], to: [3.0, 6.5], thickness: 0.1}
  # N
  - {from: [4.5, 2.5], to: [4.5, 6.5], thickness: 0.1}
  - {from: [4.5, 6.5], to: [6.5, 2.5], thickness: 0.1}
  - {from: [6.5, 2.5], to: [6.5, 6.5], thickness: 0.1}
  # I (stem and serifs)
  - {from: [8.5, 2.5], to: [8.5, 6.5], thickness: 0.1}
  - {from: [7.5, 6.5], to: [9.5, 6.5], thickness: 0.1}
  - {from: [7.5, 2.5], to: [9.5, 2.5], thickness: 0.1}
  # X
  - {from: [10.5, 2.5], to: [12.5, 6.5], thickness: 0.1}
  - {from: [10.5, 6.5], to: [12.5, 2.5], thickness: 0.1}
