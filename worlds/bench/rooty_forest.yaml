# Bench scene: a forest whose trees spread roots over the ground: four per tree, 10-14 cm high
# (above the ground around them; the boxes are sunk 4 cm into it), 1.2-1.8 m long from the
# trunk, as the roots that the robot hit in a forest of real tree meshes. Higher than the 8 cm
# the Husky climbs: the planner must treat them as obstacles. Trees 8 m apart or more.
name: rooty_forest
description: "44 x 44 m forest on hills, relief 1.5 m: 18 trees, each with 4 roots 10-14 cm high reaching 1.2-1.8 m"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 20.0, slope_deg: 0, seed: 31}
  friction: 1.0
objects:
  - {name: tree_1, type: tree, position: [-4.7, 16.2, 0], height: 8.3, crown_radius: 2.6, trunk_radius: 0.23}
  - {name: root_1_1, type: box, class: vegetation, position: [-4.40, 16.95, -0.04], yaw_deg: 69, size: [1.22, 0.22, 0.17]}
  - {name: root_1_2, type: box, class: vegetation, position: [-5.37, 16.72, -0.04], yaw_deg: 144, size: [1.36, 0.22, 0.14]}
  - {name: root_1_3, type: box, class: vegetation, position: [-5.12, 15.27, -0.04], yaw_deg: 245, size: [1.74, 0.22, 0.14]}
  - {name: root_1_4, type: box, class: vegetation, position: [-3.97, 15.66, -0.04], yaw_deg: 322, size: [1.44, 0.22, 0.17]}
  - {name: tree_2, type: tree, position: [13.1, -10.9, 0], height: 9.5, crown_radius: 2.2, trunk_radius: 0.23}
  - {name: root_2_1, type: box, class: vegetation, position: [13.23, -9.83, -0.04], yaw_deg: 80, size: [1.75, 0.22, 0.15]}
  - {name: root_2_2, type: box, class: vegetation, position: [12.15, -11.21, -0.04], yaw_deg: 201, size: [1.58, 0.22, 0.18]}
  - {name: root_2_3, type: box, class: vegetation, position: [12.73, -11.60, -0.04], yaw_deg: 247, size: [1.24, 0.22, 0.18]}
  - {name: root_2_4, type: box, class: vegetation, position: [13.84, -11.21, -0.04], yaw_deg: 336, size: [1.36, 0.22, 0.18]}
  - {name: tree_3, type: tree, position: [14.1, 5.2, 0], height: 8.6, crown_radius: 2.3, trunk_radius: 0.22}
  - {name: root_3_1, type: box, class: vegetation, position: [15.07, 5.52, -0.04], yaw_deg: 20, size: [1.66, 0.22, 0.15]}
  - {name: root_3_2, type: box, class: vegetation, position: [13.69, 5.86, -0.04], yaw_deg: 123, size: [1.27, 0.22, 0.17]}
  - {name: root_3_3, type: box, class: vegetation, position: [13.60, 4.43, -0.04], yaw_deg: 235, size: [1.49, 0.22, 0.17]}
  - {name: root_3_4, type: box, class: vegetation, position: [14.85, 4.54, -0.04], yaw_deg: 318, size: [1.60, 0.22, 0.18]}
  - {name: tree_4, type: tree, position: [-17.4, 17.2, 0], height: 13.0, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: root_4_1, type: box, class: vegetation, position: [-17.26, 18.05, -0.04], yaw_deg: 81, size: [1.30, 0.22, 0.17]}
  - {name: root_4_2, type: box, class: vegetation, position: [-18.30, 17.80, -0.04], yaw_deg: 147, size: [1.78, 0.22, 0.17]}
  - {name: root_4_3, type: box, class: vegetation, position: [-17.13, 16.22, -0.04], yaw_deg: 285, size: [1.66, 0.22, 0.15]}
  - {name: root_4_4, type: box, class: vegetation, position: [-16.45, 17.37, -0.04], yaw_deg: 369, size: [1.51, 0.22, 0.14]}
  - {name: tree_5, type: tree, position: [-9.3, -7.4, 0], height: 9.0, crown_radius: 2.1, trunk_radius: 0.26}
  - {name: root_5_1, type: box, class: vegetation, position: [-8.68, -6.80, -0.04], yaw_deg: 43, size: [1.24, 0.22, 0.16]}
  - {name: root_5_2, type: box, class: vegetation, position: [-10.10, -6.68, -0.04], yaw_deg: 140, size: [1.71, 0.22, 0.18]}
  - {name: root_5_3, type: box, class: vegetation, position: [-10.16, -8.02, -0.04], yaw_deg: 216, size: [1.76, 0.22, 0.17]}
  - {name: root_5_4, type: box, class: vegetation, position: [-8.70, -8.02, -0.04], yaw_deg: 312, size: [1.32, 0.22, 0.16]}
  - {name: tree_6, type: tree, position: [-14.3, 7.1, 0], height: 11.8, crown_radius: 2.4, trunk_radius: 0.26}
  - {name: root_6_1, type: box, class: vegetation, position: [-13.47, 7.52, -0.04], yaw_deg: 28, size: [1.41, 0.22, 0.15]}
  - {name: root_6_2, type: box, class: vegetation, position: [-14.68, 8.05, -0.04], yaw_deg: 113, size: [1.67, 0.22, 0.15]}
  - {name: root_6_3, type: box, class: vegetation, position: [-15.36, 7.14, -0.04], yaw_deg: 177, size: [1.77, 0.22, 0.18]}
  - {name: root_6_4, type: box, class: vegetation, position: [-13.89, 6.24, -0.04], yaw_deg: 294, size: [1.45, 0.22, 0.15]}
  - {name: tree_7, type: tree, position: [5.2, -15.3, 0], height: 11.8, crown_radius: 1.8, trunk_radius: 0.23}
  - {name: root_7_1, type: box, class: vegetation, position: [5.90, -14.86, -0.04], yaw_deg: 29, size: [1.32, 0.22, 0.15]}
  - {name: root_7_2, type: box, class: vegetation, position: [4.39, -14.87, -0.04], yaw_deg: 153, size: [1.39, 0.22, 0.15]}
  - {name: root_7_3, type: box, class: vegetation, position: [4.54, -15.76, -0.04], yaw_deg: 218, size: [1.24, 0.22, 0.16]}
  - {name: root_7_4, type: box, class: vegetation, position: [5.92, -15.92, -0.04], yaw_deg: 319, size: [1.63, 0.22, 0.15]}
  - {name: tree_8, type: tree, position: [-17.5, -12.5, 0], height: 13.0, crown_radius: 2.5, trunk_radius: 0.28}
  - {name: root_8_1, type: box, class: vegetation, position: [-17.07, -11.43, -0.04], yaw_deg: 69, size: [1.73, 0.22, 0.16]}
  - {name: root_8_2, type: box, class: vegetation, position: [-18.23, -11.98, -0.04], yaw_deg: 148, size: [1.34, 0.22, 0.16]}
  - {name: root_8_3, type: box, class: vegetation, position: [-18.30, -13.06, -0.04], yaw_deg: 216, size: [1.59, 0.22, 0.15]}
  - {name: root_8_4, type: box, class: vegetation, position: [-16.79, -13.27, -0.04], yaw_deg: 310, size: [1.63, 0.22, 0.15]}
  - {name: tree_9, type: tree, position: [-8.3, -17.2, 0], height: 12.5, crown_radius: 2.5, trunk_radius: 0.30}
  - {name: root_9_1, type: box, class: vegetation, position: [-7.23, -16.82, -0.04], yaw_deg: 20, size: [1.68, 0.22, 0.18]}
  - {name: root_9_2, type: box, class: vegetation, position: [-8.74, -16.42, -0.04], yaw_deg: 123, size: [1.33, 0.22, 0.14]}
  - {name: root_9_3, type: box, class: vegetation, position: [-9.20, -17.42, -0.04], yaw_deg: 194, size: [1.46, 0.22, 0.17]}
  - {name: root_9_4, type: box, class: vegetation, position: [-8.25, -18.22, -0.04], yaw_deg: 270, size: [1.58, 0.22, 0.17]}
  - {name: tree_10, type: tree, position: [4.9, -1.6, 0], height: 9.1, crown_radius: 2.1, trunk_radius: 0.29}
  - {name: root_10_1, type: box, class: vegetation, position: [5.72, -0.99, -0.04], yaw_deg: 38, size: [1.60, 0.22, 0.15]}
  - {name: root_10_2, type: box, class: vegetation, position: [4.53, -0.65, -0.04], yaw_deg: 111, size: [1.60, 0.22, 0.17]}
  - {name: root_10_3, type: box, class: vegetation, position: [3.94, -2.18, -0.04], yaw_deg: 210, size: [1.74, 0.22, 0.15]}
  - {name: root_10_4, type: box, class: vegetation, position: [5.14, -2.71, -0.04], yaw_deg: 283, size: [1.74, 0.22, 0.17]}
  - {name: tree_11, type: tree, position: [9.3, 18.3, 0], height: 11.2, crown_radius: 1.8, trunk_radius: 0.28}
  - {name: root_11_1, type: box, class: vegetation, position: [10.27, 18.76, -0.04], yaw_deg: 25, size: [1.79, 0.22, 0.17]}
  - {name: root_11_2, type: box, class: vegetation, position: [8.60, 19.06, -0.04], yaw_deg: 130, size: [1.58, 0.22, 0.16]}
  - {name: root_11_3, type: box, class: vegetation, position: [8.66, 17.40, -0.04], yaw_deg: 236, size: [1.69, 0.22, 0.15]}
  - {name: root_11_4, type: box, class: vegetation, position: [9.65, 17.47, -0.04], yaw_deg: 295, size: [1.36, 0.22, 0.17]}
  - {name: tree_12, type: tree, position: [-5.3, 0.1, 0], height: 11.1, crown_radius: 2.2, trunk_radius: 0.30}
  - {name: root_12_1, type: box, class: vegetation, position: [-4.81, 0.81, -0.04], yaw_deg: 55, size: [1.30, 0.22, 0.14]}
  - {name: root_12_2, type: box, class: vegetation, position: [-6.11, 0.69, -0.04], yaw_deg: 142, size: [1.48, 0.22, 0.16]}
  - {name: root_12_3, type: box, class: vegetation, position: [-5.40, -0.84, -0.04], yaw_deg: 266, size: [1.34, 0.22, 0.16]}
  - {name: root_12_4, type: box, class: vegetation, position: [-4.25, -0.03, -0.04], yaw_deg: 354, size: [1.67, 0.22, 0.17]}
  - {name: tree_13, type: tree, position: [18.1, 15.5, 0], height: 10.7, crown_radius: 2.3, trunk_radius: 0.26}
  - {name: root_13_1, type: box, class: vegetation, position: [17.83, 16.60, -0.04], yaw_deg: 104, size: [1.76, 0.22, 0.18]}
  - {name: root_13_2, type: box, class: vegetation, position: [17.13, 15.61, -0.04], yaw_deg: 176, size: [1.52, 0.22, 0.18]}
  - {name: root_13_3, type: box, class: vegetation, position: [18.28, 14.70, -0.04], yaw_deg: 283, size: [1.28, 0.22, 0.18]}
  - {name: root_13_4, type: box, class: vegetation, position: [18.99, 15.35, -0.04], yaw_deg: 348, size: [1.42, 0.22, 0.16]}
  - {name: tree_14, type: tree, position: [-15.3, -2.0, 0], height: 9.4, crown_radius: 1.9, trunk_radius: 0.20}
  - {name: root_14_1, type: box, class: vegetation, position: [-14.43, -1.46, -0.04], yaw_deg: 32, size: [1.64, 0.22, 0.15]}
  - {name: root_14_2, type: box, class: vegetation, position: [-15.84, -1.24, -0.04], yaw_deg: 129, size: [1.57, 0.22, 0.16]}
  - {name: root_14_3, type: box, class: vegetation, position: [-16.08, -2.60, -0.04], yaw_deg: 217, size: [1.77, 0.22, 0.16]}
  - {name: root_14_4, type: box, class: vegetation, position: [-14.42, -2.57, -0.04], yaw_deg: 324, size: [1.74, 0.22, 0.17]}
  - {name: tree_15, type: tree, position: [14.7, -2.8, 0], height: 12.8, crown_radius: 2.2, trunk_radius: 0.27}
  - {name: root_15_1, type: box, class: vegetation, position: [15.46, -2.34, -0.04], yaw_deg: 35, size: [1.34, 0.22, 0.15]}
  - {name: root_15_2, type: box, class: vegetation, position: [14.43, -1.85, -0.04], yaw_deg: 107, size: [1.64, 0.22, 0.17]}
  - {name: root_15_3, type: box, class: vegetation, position: [13.69, -3.10, -0.04], yaw_deg: 194, size: [1.72, 0.22, 0.15]}
  - {name: root_15_4, type: box, class: vegetation, position: [15.03, -3.70, -0.04], yaw_deg: 289, size: [1.37, 0.22, 0.15]}
  - {name: tree_16, type: tree, position: [18.7, -18.4, 0], height: 10.2, crown_radius: 2.6, trunk_radius: 0.28}
  - {name: root_16_1, type: box, class: vegetation, position: [19.69, -17.94, -0.04], yaw_deg: 23, size: [1.75, 0.22, 0.18]}
  - {name: root_16_2, type: box, class: vegetation, position: [18.70, -17.26, -0.04], yaw_deg: 89, size: [1.78, 0.22, 0.15]}
  - {name: root_16_3, type: box, class: vegetation, position: [17.76, -18.67, -0.04], yaw_deg: 198, size: [1.48, 0.22, 0.14]}
  - {name: root_16_4, type: box, class: vegetation, position: [18.47, -19.32, -0.04], yaw_deg: 257, size: [1.47, 0.22, 0.18]}
  - {name: tree_17, type: tree, position: [5.4, 7.1, 0], height: 8.6, crown_radius: 2.2, trunk_radius: 0.22}
  - {name: root_17_1, type: box, class: vegetation, position: [5.56, 7.82, -0.04], yaw_deg: 80, size: [1.21, 0.22, 0.16]}
  - {name: root_17_2, type: box, class: vegetation, position: [4.63, 7.22, -0.04], yaw_deg: 168, size: [1.30, 0.22, 0.17]}
  - {name: root_17_3, type: box, class: vegetation, position: [5.02, 6.09, -0.04], yaw_deg: 247, size: [1.76, 0.22, 0.15]}
  - {name: root_17_4, type: box, class: vegetation, position: [6.11, 6.50, -0.04], yaw_deg: 321, size: [1.43, 0.22, 0.15]}
  - {name: tree_18, type: tree, position: [-1.9, -11.1, 0], height: 9.3, crown_radius: 2.0, trunk_radius: 0.22}
  - {name: root_18_1, type: box, class: vegetation, position: [-1.11, -10.86, -0.04], yaw_deg: 18, size: [1.24, 0.22, 0.15]}
  - {name: root_18_2, type: box, class: vegetation, position: [-1.76, -10.24, -0.04], yaw_deg: 84, size: [1.41, 0.22, 0.14]}
  - {name: root_18_3, type: box, class: vegetation, position: [-2.66, -11.69, -0.04], yaw_deg: 216, size: [1.62, 0.22, 0.15]}
  - {name: root_18_4, type: box, class: vegetation, position: [-1.90, -12.06, -0.04], yaw_deg: 268, size: [1.53, 0.22, 0.14]}
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-28, -28, 22], target: [0, 0, 0]}
region:
  polygon: [[-22, -22], [22, -22], [22, 22], [-22, 22]]
