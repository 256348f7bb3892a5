# An empty plane, for tests and calibration.
name: flat
description: empty 100 x 100 m plane at friction 1.0
terrain:
  plane: {size: [100, 100]}
  friction: 1.0
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
region:
  disc: {center: [0, 0], radius: 40}
