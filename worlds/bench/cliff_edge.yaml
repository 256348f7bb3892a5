# Bench scene: a terrace above a 2.5 m cliff. The region is the upper terrace and the rim, with 1 m
# of the lower ground below it; the robot starts on top and must scan along the rim without
# going over it (the foot of the cliff is hidden from above, as at a surveyed site's edge drop).
# A ramp down at y = 13-18 m leaves the region: paths stay inside it. Terrain: maps/cliff_edge.png
# (worlds/sources/cliff_heightmap.py).
name: cliff_edge
description: "25 x 44 m: an upper terrace to a 2.5 m cliff at x = 0, 1 m of the ground below, a ramp down leaving the region"
terrain:
  heightmap: {file: maps/cliff_edge.png, size: [60, 60], height_range: [0, 3]}
  friction: 1.0
objects:
  - {name: shed, type: box, class: building, position: [-14, -10, -0.1], yaw_deg: 15, size: [5, 4, 3]}
  - {name: pine_1, type: tree, position: [-8, 12, 0], height: 9, crown_radius: 2.0}
  - {name: pine_2, type: tree, position: [-16, 4, 0], height: 8, crown_radius: 1.8}
  - {name: rock_1, type: box, class: rock, position: [9, -6, -0.1], yaw_deg: 30, size: [1.8, 1.5, 1.4]}
  - {name: rock_2, type: box, class: rock, position: [14, 8, -0.1], yaw_deg: 70, size: [2.2, 1.6, 1.7]}
  - {name: hut, type: box, class: building, position: [15, -14, -0.1], yaw_deg: -10, size: [5, 4, 3]}
robot:
  spawn: {x: -8, y: -4, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-34, -30, 24], target: [-10, 0, 2]}
region:
  polygon: [[-24, -22], [1, -22], [1, 22], [-24, 22]]
