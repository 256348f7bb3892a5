# Flat ground with patches of lower grip across the courses of worlds/paths (materials and
# their sources: docs/worlds.md#friction-zones).
name: mud
description: 100 x 100 m plane, wet grass beyond x = 2 m, a mud band and an ice patch
terrain:
  plane: {size: [100, 100]}
  friction: 1.0
  zones:
    - {name: ice patch, material: ice, polygon: [[6, -2], [10, -2], [10, 12], [6, 12]]}
    - {name: mud band, material: mud, polygon: [[-30, 4], [30, 4], [30, 7], [-30, 7]]}
    - {name: meadow, material: wet-grass, polygon: [[2, -30], [30, -30], [30, 30], [2, 30]]}
robot:
  spawn: {x: 0, y: 0, yaw_deg: 0}
region:
  disc: {center: [0, 0], radius: 40}
