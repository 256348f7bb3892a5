# A closed room for the baseline tests: 16 x 16 m inside four 2 m walls, a crate inside.
name: box_room
description: "16 x 16 m room walled on all four sides, one crate: a planner must never drive into a wall"
terrain:
  plane: {size: [30, 30]}
  friction: 1.0
objects:
  - {name: wall_north, type: box, class: wall, position: [0, 8.15, 0], size: [16.6, 0.3, 2]}
  - {name: wall_south, type: box, class: wall, position: [0, -8.15, 0], size: [16.6, 0.3, 2]}
  - {name: wall_east, type: box, class: wall, position: [8.15, 0, 0], size: [0.3, 16, 2]}
  - {name: wall_west, type: box, class: wall, position: [-8.15, 0, 0], size: [0.3, 16, 2]}
  - {name: crate, type: box, class: other, position: [3, -2, 0], size: [1.5, 1.5, 1]}
robot:
  spawn: {x: -3, y: 2, yaw_deg: 0}
sensor: pandar40p
region:
  polygon: [[-8, -8], [8, -8], [8, 8], [-8, 8]]
