# Bench scene: narrow passages. A forest with a winding trail (y = 6 sin(x / 8)) kept clear of trees.
name: forest_trail
description: "67 trees on a jittered 5 m grid, a 4 m+ wide winding trail through them; 44 x 44 m region"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 2.0, feature_size: 25.0, slope_deg: 0, seed: 14}
  friction: 1.0
objects:
  - {name: tree_1, type: tree, position: [-21.2, -19.4, 0], height: 9.3, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: tree_2, type: tree, position: [-20.7, -15.7, 0], height: 9.7, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_3, type: tree, position: [-20.6, -9.4, 0], height: 8.0, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_4, type: tree, position: [-20.7, 5.9, 0], height: 9.2, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_5, type: tree, position: [-19.8, 10.5, 0], height: 6.8, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_6, type: tree, position: [-21.1, 14.5, 0], height: 6.4, crown_radius: 1.4, trunk_radius: 0.25}
  - {name: tree_7, type: tree, position: [-18.6, 19.7, 0], height: 11.0, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_8, type: tree, position: [-14.7, -18.9, 0], height: 9.4, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_9, type: tree, position: [-14.7, -14.6, 0], height: 6.9, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_10, type: tree, position: [-13.9, -10.0, 0], height: 7.0, crown_radius: 1.7, trunk_radius: 0.25}
  - {name: tree_11, type: tree, position: [-15.0, -1.2, 0], height: 10.1, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_12, type: tree, position: [-15.7, 3.6, 0], height: 9.7, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_13, type: tree, position: [-14.9, 8.8, 0], height: 8.4, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_14, type: tree, position: [-14.9, 14.9, 0], height: 8.4, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_15, type: tree, position: [-14.7, 18.8, 0], height: 8.4, crown_radius: 1.4, trunk_radius: 0.25}
  - {name: tree_16, type: tree, position: [-8.9, -18.7, 0], height: 6.3, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_17, type: tree, position: [-9.4, -14.8, 0], height: 6.1, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_18, type: tree, position: [-8.7, -10.2, 0], height: 7.7, crown_radius: 1.8, trunk_radius: 0.25}
  - {name: tree_19, type: tree, position: [-10.6, -0.9, 0], height: 9.1, crown_radius: 1.7, trunk_radius: 0.25}
  - {name: tree_20, type: tree, position: [-10.7, 4.7, 0], height: 6.2, crown_radius: 1.5, trunk_radius: 0.25}
  - {name: tree_21, type: tree, position: [-8.6, 10.3, 0], height: 7.4, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: tree_22, type: tree, position: [-10.4, 14.3, 0], height: 6.2, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_23, type: tree, position: [-10.9, 19.2, 0], height: 10.4, crown_radius: 1.5, trunk_radius: 0.25}
  - {name: tree_24, type: tree, position: [-5.8, -19.7, 0], height: 10.6, crown_radius: 1.5, trunk_radius: 0.25}
  - {name: tree_25, type: tree, position: [-4.2, -15.4, 0], height: 8.8, crown_radius: 1.8, trunk_radius: 0.25}
  - {name: tree_26, type: tree, position: [-3.7, -9.2, 0], height: 8.5, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_27, type: tree, position: [-4.2, 4.4, 0], height: 10.6, crown_radius: 1.8, trunk_radius: 0.25}
  - {name: tree_28, type: tree, position: [-5.8, 11.3, 0], height: 8.3, crown_radius: 1.5, trunk_radius: 0.25}
  - {name: tree_29, type: tree, position: [-5.7, 13.8, 0], height: 7.0, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_30, type: tree, position: [-6.1, 19.3, 0], height: 8.2, crown_radius: 1.7, trunk_radius: 0.25}
  - {name: tree_31, type: tree, position: [-0.4, -19.1, 0], height: 7.3, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_32, type: tree, position: [-0.2, -16.1, 0], height: 7.1, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_33, type: tree, position: [0.7, -11.1, 0], height: 9.3, crown_radius: 1.4, trunk_radius: 0.25}
  - {name: tree_34, type: tree, position: [0.4, -4.5, 0], height: 7.8, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: tree_35, type: tree, position: [-1.4, 4.7, 0], height: 7.3, crown_radius: 1.7, trunk_radius: 0.25}
  - {name: tree_36, type: tree, position: [1.3, 11.1, 0], height: 6.3, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_37, type: tree, position: [1.3, 15.1, 0], height: 6.5, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: tree_38, type: tree, position: [-0.2, 21.4, 0], height: 10.4, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_39, type: tree, position: [6.3, -21.3, 0], height: 10.0, crown_radius: 1.5, trunk_radius: 0.25}
  - {name: tree_40, type: tree, position: [3.9, -15.4, 0], height: 8.9, crown_radius: 1.2, trunk_radius: 0.25}
  - {name: tree_41, type: tree, position: [4.8, -9.1, 0], height: 8.5, crown_radius: 1.7, trunk_radius: 0.25}
  - {name: tree_42, type: tree, position: [4.4, -3.6, 0], height: 7.2, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_43, type: tree, position: [5.4, -1.5, 0], height: 11.0, crown_radius: 1.4, trunk_radius: 0.25}
  - {name: tree_44, type: tree, position: [6.2, 11.1, 0], height: 8.0, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_45, type: tree, position: [4.5, 16.3, 0], height: 6.1, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_46, type: tree, position: [6.4, 20.9, 0], height: 9.5, crown_radius: 2.2, trunk_radius: 0.25}
  - {name: tree_47, type: tree, position: [10.1, -19.0, 0], height: 8.2, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: tree_48, type: tree, position: [8.7, -15.2, 0], height: 8.9, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_49, type: tree, position: [9.8, -9.5, 0], height: 10.8, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_50, type: tree, position: [9.1, -6.4, 0], height: 10.3, crown_radius: 1.7, trunk_radius: 0.25}
  - {name: tree_51, type: tree, position: [9.7, 0.1, 0], height: 6.6, crown_radius: 1.4, trunk_radius: 0.25}
  - {name: tree_52, type: tree, position: [8.8, 16.1, 0], height: 8.8, crown_radius: 1.2, trunk_radius: 0.25}
  - {name: tree_53, type: tree, position: [10.5, 20.6, 0], height: 9.2, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_54, type: tree, position: [14.8, -20.8, 0], height: 9.7, crown_radius: 1.8, trunk_radius: 0.25}
  - {name: tree_55, type: tree, position: [15.6, -15.9, 0], height: 7.9, crown_radius: 1.9, trunk_radius: 0.25}
  - {name: tree_56, type: tree, position: [14.7, -9.7, 0], height: 8.4, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_57, type: tree, position: [14.5, -5.0, 0], height: 10.1, crown_radius: 1.5, trunk_radius: 0.25}
  - {name: tree_58, type: tree, position: [14.0, 0.4, 0], height: 6.7, crown_radius: 2.1, trunk_radius: 0.25}
  - {name: tree_59, type: tree, position: [15.1, 15.5, 0], height: 8.4, crown_radius: 1.8, trunk_radius: 0.25}
  - {name: tree_60, type: tree, position: [14.6, 21.4, 0], height: 6.9, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_61, type: tree, position: [18.6, -20.0, 0], height: 6.3, crown_radius: 1.3, trunk_radius: 0.25}
  - {name: tree_62, type: tree, position: [20.3, -13.8, 0], height: 7.5, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_63, type: tree, position: [19.9, -9.7, 0], height: 7.8, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_64, type: tree, position: [21.1, -4.8, 0], height: 7.8, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_65, type: tree, position: [21.2, 9.0, 0], height: 7.0, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: tree_66, type: tree, position: [18.8, 16.0, 0], height: 7.1, crown_radius: 1.6, trunk_radius: 0.25}
  - {name: tree_67, type: tree, position: [20.3, 18.8, 0], height: 9.9, crown_radius: 1.6, trunk_radius: 0.25}
robot:
  spawn: {x: -18, y: -4.67, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-26, -26, 20], target: [0, 0, 0]}
region:
  polygon: [[-22, -22], [22, -22], [22, 22], [-22, 22]]
