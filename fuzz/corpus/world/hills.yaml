# Rolling procedural hills with mostly 10-15 degree slopes.
name: hills
description: 80 x 80 m procedural heightfield, relief 5 m, hills about 30 m across
terrain:
  heightfield:
    size: [80, 80]
    resolution: 0.5
    relief: 5.0
    feature_size: 30.0
    slope_deg: 0
    seed: 7
  friction: 1.0
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
region:
  disc: {center: [0, 0], radius: 35}
