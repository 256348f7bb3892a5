# A plane rolled 18 degrees about x: paths along x traverse the slope, downhill to the right.
name: side_slope
description: 100 x 100 m plane, an 18 degree side slope across x (down toward -y)
terrain:
  plane: {size: [100, 100], rpy_deg: [18, 0, 0]}
  friction: 1.0
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
region:
  disc: {center: [0, 0], radius: 40}
