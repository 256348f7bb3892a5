# Bench scene: narrow passages. Four city blocks with a 6 m cross of streets and a 5 m ring road.
name: streets
description: "four 14 x 14 m building blocks, 6 m streets crossing at the origin, a ring road; 44 x 44 m region"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 25.0, slope_deg: 0, seed: 11}
  friction: 1.0
objects:
  - {name: block_1, type: box, class: building, position: [10, 10, -0.5], size: [14, 14, 8]}
  - {name: block_2, type: box, class: building, position: [-10, 10, -0.5], size: [14, 14, 10]}
  - {name: block_3, type: box, class: building, position: [-10, -10, -0.5], size: [14, 14, 6]}
  - {name: block_4, type: box, class: building, position: [10, -10, -0.5], size: [14, 14, 12]}
  - {name: kerb_tree_1, type: tree, position: [3.5, 20, 0], height: 6, crown_radius: 1.5}
  - {name: kerb_tree_2, type: tree, position: [-20, -3.5, 0], height: 6, crown_radius: 1.5}
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-26, -26, 22], target: [0, 0, 0]}
region:
  polygon: [[-22, -22], [22, -22], [22, 22], [-22, 22]]
