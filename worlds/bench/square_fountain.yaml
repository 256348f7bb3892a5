# Bench scene: open square. About 50 x 50 m with three buildings and a fountain square, like the paper's S-scene 1.
name: square_fountain
description: "50 x 50 m square: town hall, church, market hall, a 6 m fountain, two trees, a bench"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 25.0, slope_deg: 0, seed: 15}
  friction: 1.0
objects:
  - {name: town_hall, type: box, class: building, position: [0, 19, -0.5], size: [20, 8, 10]}
  - {name: church, type: box, class: building, position: [-19, -2, -0.5], yaw_deg: 5, size: [8, 16, 14]}
  - {name: market, type: box, class: building, position: [16, -14, -0.5], yaw_deg: -10, size: [12, 10, 6]}
  - {name: fountain, type: cylinder, class: other, position: [0, 0, -0.2], radius: 3.0, height: 1.4}
  - {name: lime_1, type: tree, position: [9, 6, 0], height: 7, crown_radius: 2.0}
  - {name: lime_2, type: tree, position: [-8, -10, 0], height: 7, crown_radius: 2.0}
  - {name: bench_1, type: box, class: other, position: [5, -5, 0], yaw_deg: 45, size: [2.0, 0.6, 0.5]}
robot:
  spawn: {x: 0, y: -8, yaw_deg: 90}
sensor: pandar40p
camera: {position: [-28, -30, 24], target: [0, 0, 0]}
region:
  polygon: [[-25, -25], [25, -25], [25, 25], [-25, 25]]
