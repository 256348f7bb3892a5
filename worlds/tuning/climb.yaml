# A plane pitched 15 degrees: heading +x climbs, heading -x descends (a U-turn does both).
name: climb
description: 100 x 100 m plane, a 15 degree slope up along +x
terrain:
  plane: {size: [100, 100], rpy_deg: [0, -15, 0]}
  friction: 1.0
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
region:
  disc: {center: [0, 0], radius: 40}
