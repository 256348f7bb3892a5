# How close to the 5 m circle on hills (RMS 0.65 m with the pure pursuit's defaults, 0.21 m with
# Stanley's) a tuned Stanley gets, slowing down allowed: the issue's bar is 0.1 m RMS.
# `autoscan tune experiments/tuning/hills-circle5.yaml --out runs/tune-hills-circle5`.
name: hills-circle5
tracker: stanley
training:
  - {world: ../../worlds/hills.yaml, path: ../../worlds/paths/circle5.csv}
held_out:
  - {world: ../../worlds/hills.yaml, path: ../../worlds/paths/circle10.csv}
  - {world: ../../worlds/hills.yaml, path: ../../worlds/paths/figure8.csv}
params:
  stanley.gain: {min: 0.3, max: 6}
  stanley.softening: {min: 0.05, max: 2}
  stanley.heading-gain: {min: 1, max: 10}
  stanley.speed: {min: 0.2, max: 1}
objective: {rms: 1, max: 0, time: 0, energy: 0, unfinished: 10}
algorithm: neldermead
evaluations: 100
