# Bench scene: narrow passages. Rows of long buildings with 3.5 m alleys and cross streets at both ends.
name: alleys
description: "four 30 x 6 m building rows, 3.5 m alleys between them, 5 m cross streets at x = +-17.5; 44 x 40 m region"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 25.0, slope_deg: 0, seed: 12}
  friction: 1.0
objects:
  - {name: row_1, type: box, class: building, position: [0, -14.25, -0.5], size: [30, 6, 7]}
  - {name: row_2, type: box, class: building, position: [0, -4.75, -0.5], size: [30, 6, 8]}
  - {name: row_3, type: box, class: building, position: [0, 4.75, -0.5], size: [30, 6, 9]}
  - {name: row_4, type: box, class: building, position: [0, 14.25, -0.5], size: [30, 6, 10]}
  - {name: bin_1, type: box, class: other, position: [6, 0.9, 0], size: [1.0, 0.6, 1.2]}
  - {name: bin_2, type: box, class: other, position: [-8, -9.5, -0.1], size: [1.0, 0.6, 1.3]}
robot:
  spawn: {x: -12, y: 0, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-28, -22, 20], target: [0, 0, 0]}
region:
  polygon: [[-22, -20], [22, -20], [22, 20], [-22, 20]]
