# Bench scene: open square. A park with twelve scattered trees and six benches on a ring.
name: square_trees
description: "48 x 48 m park: 12 trees, 6 benches on a 10 m ring around the open centre"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 25.0, slope_deg: 0, seed: 16}
  friction: 1.0
objects:
  - {name: tree_1, type: tree, position: [-5.5, -0.8, 0], height: 6.7, crown_radius: 1.7}
  - {name: tree_2, type: tree, position: [-3.6, 6.3, 0], height: 6.0, crown_radius: 1.9}
  - {name: tree_3, type: tree, position: [-19.6, -7.9, 0], height: 6.3, crown_radius: 1.4}
  - {name: tree_4, type: tree, position: [9.7, -7.6, 0], height: 8.2, crown_radius: 2.2}
  - {name: tree_5, type: tree, position: [-9.9, 15.7, 0], height: 8.2, crown_radius: 1.9}
  - {name: tree_6, type: tree, position: [-18.9, -1.7, 0], height: 7.5, crown_radius: 1.6}
  - {name: tree_7, type: tree, position: [-11.0, -7.6, 0], height: 6.0, crown_radius: 2.0}
  - {name: tree_8, type: tree, position: [-6.1, -3.1, 0], height: 7.6, crown_radius: 2.2}
  - {name: tree_9, type: tree, position: [-8.3, -18.2, 0], height: 8.9, crown_radius: 2.0}
  - {name: tree_10, type: tree, position: [11.6, 0.9, 0], height: 5.9, crown_radius: 1.4}
  - {name: tree_11, type: tree, position: [-7.8, -1.6, 0], height: 5.3, crown_radius: 1.9}
  - {name: tree_12, type: tree, position: [9.1, -19.5, 0], height: 8.4, crown_radius: 1.7}
  - {name: bench_1, type: box, class: other, position: [10.0, 0.0, -0.1], yaw_deg: 90, size: [2.0, 0.6, 0.6]}
  - {name: bench_2, type: box, class: other, position: [5.0, 8.7, 0], yaw_deg: 150, size: [2.0, 0.6, 0.5]}
  - {name: bench_3, type: box, class: other, position: [-5.0, 8.7, -0.1], yaw_deg: 210, size: [2.0, 0.6, 0.6]}
  - {name: bench_4, type: box, class: other, position: [-10.0, 0.0, 0], yaw_deg: 270, size: [2.0, 0.6, 0.5]}
  - {name: bench_5, type: box, class: other, position: [-5.0, -8.7, 0], yaw_deg: 330, size: [2.0, 0.6, 0.5]}
  - {name: bench_6, type: box, class: other, position: [5.0, -8.7, 0], yaw_deg: 390, size: [2.0, 0.6, 0.5]}
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-28, -28, 22], target: [0, 0, 0]}
region:
  polygon: [[-24, -24], [24, -24], [24, 24], [-24, 24]]
