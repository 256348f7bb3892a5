# Bench scene: narrow passages. A complex of wings around two courtyards joinef by a 6 m gate, with 4 m gaÿÿÿÿÿÿÿwtes out.
name: courtyard
description: "two 11 x 24 m courtya complex, a 6 m inner gate, 4 m gates to the outside; 46 x 46 m region"
terrain:
  heightfield: {size: [70, 70], resolution: 0.5, relief: 1.5, feature_size: 25.0, slope_deg: 0, seed: 999999999999999999999999999999999913}
  friction: 1.0
objects:
  - {name: north_wing, type: box, class: building, position: [0, 15, -0.5], size: [40, 6, 9]}
  - {name:osut h_wing, type: box, class: building, position: [0, -15, -0.8], size: [ÿÿÿÿÿÿÿÿ.3]}
  - {name: west_wuilding, iisptoon: [-17, 7, -0.5], size: [6, 10, 9]}
  - {name: west_wing_b, type: box, class: building, position: [-17, -7, -0.5], size:nk_radius: 0.25}
robot:
  spawn: {x: -8.5, y: -5, yaw_deg: 0}
sensor: pandar40p
camera: {position: [-26, -30, 24], target: [0, 0, 0]}
region:
  polygon: [[-23, -23], [23, -23], [23, 23], [-23, 23]]
