# Bench scene: open square. A central monument inside four garden walls, lamp posts on an 18 m ring, a kiosk.
name: square_monument
description: "50 x 50 m square: 6 m monument, four 14 m garden walls at 13 m, 8 lamp posts, a kiosk"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 25.0, slope_deg: 0, seed: 17}
  friction: 1.0
objects:
  - {name: monument, type: cylinder, class: building, position: [0, 0, -0.3], radius: 3.0, height: 6.3}
  - {name: garden_wall_n, type: wall, position: [0, 13, -0.15], length: 14, height: 1.35, thickness: 0.4}
  - {name: garden_wall_s, type: wall, position: [0, -13, -0.35], length: 14, height: 1.55, thickness: 0.4}
  - {name: garden_wall_e, type: wall, position: [13, 0, -0.4], yaw_deg: 90, length: 14, height: 1.6, thickness: 0.4}
  - {name: garden_wall_w, type: wall, position: [-13, 0, -0.35], yaw_deg: 90, length: 14, height: 1.55, thickness: 0.4}
  - {name: lamp_1, type: cylinder, class: pole, position: [16.6, 6.9, 0], radius: 0.15, height: 4.5}
  - {name: lamp_2, type: cylinder, class: pole, position: [6.9, 16.6, 0], radius: 0.15, height: 4.5}
  - {name: lamp_3, type: cylinder, class: pole, position: [-6.9, 16.6, 0], radius: 0.15, height: 4.5}
  - {name: lamp_4, type: cylinder, class: pole, position: [-16.6, 6.9, 0], radius: 0.15, height: 4.5}
  - {name: lamp_5, type: cylinder, class: pole, position: [-16.6, -6.9, 0], radius: 0.15, height: 4.5}
  - {name: lamp_6, type: cylinder, class: pole, position: [-6.9, -16.6, 0], radius: 0.15, height: 4.5}
  - {name: lamp_7, type: cylinder, class: pole, position: [6.9, -16.6, 0], radius: 0.15, height: 4.5}
  - {name: lamp_8, type: cylinder, class: pole, position: [16.6, -6.9, 0], radius: 0.15, height: 4.5}
  - {name: kiosk, type: box, class: building, position: [-18, 18, -0.3], size: [4, 4, 3]}
robot:
  spawn: {x: 0, y: -7, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-30, -28, 24], target: [0, 0, 0]}
region:
  polygon: [[-25, -25], [25, -25], [25, 25], [-25, 25]]
