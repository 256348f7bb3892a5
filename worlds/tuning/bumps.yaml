# Short, sharp bumps: a heightfield of 0.3 m relief and 3 m features, no slope overall.
name: bumps
description: 80 x 80 m heightfield, relief 0.3 m, bumps about 3 m across
terrain:
  heightfield:
    size: [80, 80]
    resolution: 0.25
    relief: 0.3
    feature_size: 3.0
    slope_deg: 0
    seed: 11
  friction: 1.0
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
region:
  disc: {center: [0, 0], radius: 35}
