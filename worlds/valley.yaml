# The default world: a gentle valley (terrain from a mesh file) with three buildings, a wall,
# a fountain and a few trees, after the paper's open squares with obstacles.
name: valley
description: 60 x 60 m valley mesh, three buildings, a wall, a fountain and trees
terrain:
  mesh: {file: meshes/valley.obj, scale: 1.0, up: z}
  friction: 1.0
objects:
  - {name: hall, type: box, class: building, position: [14, 10, -1.2], yaw_deg: 10, size: [12, 8, 6.7]}
  - {name: library, type: box, class: building, position: [-15, 12, -0.5], yaw_deg: -15, size: [9, 9, 8]}
  - {name: workshop, type: box, class: building, position: [-12, -14, -0.5], size: [14, 6, 4]}
  - {name: garden_wall, type: wall, position: [12, -12, -0.85], yaw_deg: 90, length: 12, height: 2.65, thickness: 0.3}
  - {name: fountain, type: cylinder, class: other, position: [0, 12, -0.4], radius: 2.0, height: 1.4}
  - {name: oak_1, type: tree, position: [5, -6, 0], height: 7, crown_radius: 2.0, trunk_radius: 0.25}
  - {name: oak_2, type: tree, position: [-4, 4, 0], height: 6, crown_radius: 1.8}
  - {name: pine_1, type: tree, position: [20, -2, 0], height: 9, crown_radius: 1.5}
  - {name: pine_2, type: tree, position: [-22, 0, 0], height: 8, crown_radius: 1.4}
robot:
  urdf: ../robots/husky/husky.urdf
  spawn: {x: 0, y: 0, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-22, -24, 14], target: [0, 2, 0]}
region:
  disc: {center: [0, 0], radius: 28}
