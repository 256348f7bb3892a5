# Bench scene: open square. A hilly plaza (relief 3 m) with fourteen rocks, a hut and a pine.
name: plaza_rocks
description: "48 x 48 m hilly plaza, relief 3 m: 14 rocks up to 2.5 m, a hut, a pine"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 3.0, feature_size: 25.0, slope_deg: 0, seed: 18}
  friction: 1.0
objects:
  - {name: rock_1, type: box, class: rock, position: [-12.7, 6.5, -0.2], yaw_deg: 63, size: [1.4, 1.1, 1.6]}
  - {name: rock_2, type: box, class: rock, position: [-12.7, -8.2, -0.2], yaw_deg: 15, size: [2.3, 1.1, 1.8]}
  - {name: rock_3, type: box, class: rock, position: [-7.0, 7.0, -0.2], yaw_deg: 30, size: [2.1, 2.3, 1.8]}
  - {name: rock_4, type: box, class: rock, position: [-13.2, -12.0, -0.2], yaw_deg: 63, size: [1.4, 1.7, 1.8]}
  - {name: rock_5, type: box, class: rock, position: [-11.4, -8.0, -0.2], yaw_deg: 51, size: [0.8, 2.5, 1.2]}
  - {name: rock_6, type: box, class: rock, position: [1.5, 3.7, -0.2], yaw_deg: 38, size: [1.7, 2.2, 1.8]}
  - {name: rock_7, type: box, class: rock, position: [2.1, -8.7, -0.2], yaw_deg: 80, size: [1.8, 1.7, 1.6]}
  - {name: rock_8, type: box, class: rock, position: [11.7, -12.4, -0.2], yaw_deg: 65, size: [1.9, 2.2, 1.0]}
  - {name: rock_9, type: box, class: rock, position: [-0.8, -16.0, -0.2], yaw_deg: 43, size: [2.0, 1.8, 1.7]}
  - {name: rock_10, type: box, class: rock, position: [11.6, 13.3, -0.2], yaw_deg: 61, size: [1.9, 1.6, 1.6]}
  - {name: rock_11, type: box, class: rock, position: [-13.9, -16.8, -0.2], yaw_deg: 80, size: [1.9, 1.7, 1.1]}
  - {name: rock_12, type: box, class: rock, position: [-4.3, 3.2, -0.2], yaw_deg: 17, size: [1.7, 2.1, 0.8]}
  - {name: rock_13, type: box, class: rock, position: [10.9, 13.9, -0.2], yaw_deg: 49, size: [0.9, 1.5, 1.5]}
  - {name: rock_14, type: box, class: rock, position: [-3.4, -9.2, -0.2], yaw_deg: 43, size: [1.5, 2.0, 1.0]}
  - {name: hut, type: box, class: building, position: [15, 15, -0.4], yaw_deg: 20, size: [6, 5, 3.5]}
  - {name: pine, type: tree, position: [-15, 12, 0], height: 10, crown_radius: 2.0}
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-28, -28, 22], target: [0, 0, 0]}
region:
  polygon: [[-24, -24], [24, -24], [24, 24], [-24, 24]]
