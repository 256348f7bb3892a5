# Planes at known slopes for climbing tests: 10, 20 and 30 degrees, and 50 degrees, steeper
# than the wheels' friction allows (atan(1.0) = 45 degrees). Each ramp starts at x = 2 m on its
# own lane; the robot spawns on the 10 degree lane.
name: ramps
description: four 3 m wide ramps at 10, 20, 30 and 50 degrees rising along +x from x = 2 m
terrain:
  plane: {size: [60, 60]}
  friction: 1.0
objects:
  - {name: ramp_10, type: ramp, position: [2, 0, 0], length: 8, width: 3, slope_deg: 10, top_length: 3}
  - {name: ramp_20, type: ramp, position: [2, 6, 0], length: 6, width: 3, slope_deg: 20, top_length: 3}
  - {name: ramp_30, type: ramp, position: [2, 12, 0], length: 4, width: 3, slope_deg: 30, top_length: 3}
  - {name: ramp_50, type: ramp, position: [2, 18, 0], length: 2, width: 3, slope_deg: 50, top_length: 3}
robot:
  spawn: {x: -2, y: 0, yaw_deg: 0}
region:
  polygon: [[-10, -5], [20, -5], [20, 25], [-10, 25]]
