# The trial yard with its spawn outside the region: `autoscan run` must refuse it.
name: trial_yard
description: "24 m disc on a plane with two sheds and a post: short closed-loop trials in tests"
terrain:
  plane: {size: [40, 40]}
  friction: 1.0
objects:
  - {name: shed_north, type: box, class: building, position: [0, 8, 0], size: [8, 3, 3]}
  - {name: shed_west, type: box, class: building, position: [-7, -3, 0], yaw_deg: 20, size: [3, 6, 3]}
  - {name: post, type: cylinder, class: pole, position: [5, -4, 0], radius: 0.3, height: 2.0}
robot:
  spawn: {x: 15, y: 0, yaw_deg: 0}
sensor: pandar40p
region:
  disc: {center: [0, 0], radius: 12}
