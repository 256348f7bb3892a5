# The pure pursuit's lookahead and speed tuned on four courses of worlds/tuning (and hills),
# scored again on four others: `autoscan tune experiments/tuning/pure-pursuit.yaml --out runs/tune-pure-pursuit`.
name: pure-pursuit
tracker: pure-pursuit
training:
  - {world: ../../worlds/hills.yaml, path: ../../worlds/paths/circle5.csv}
  - {world: ../../worlds/tuning/bumps.yaml, path: ../../worlds/paths/slalom.csv}
  - {world: ../../worlds/tuning/mud.yaml, path: ../../worlds/paths/uturn.csv}
  - {world: ../../worlds/tuning/side_slope.yaml, path: ../../worlds/paths/figure8.csv}
held_out:
  - {world: ../../worlds/hills.yaml, path: ../../worlds/paths/spiral.csv}
  - {world: ../../worlds/tuning/bumps.yaml, path: ../../worlds/paths/circle5.csv}
  - {world: ../../worlds/tuning/mud.yaml, path: ../../worlds/paths/dogleg.csv}
  - {world: ../../worlds/tuning/climb.yaml, path: ../../worlds/paths/uturn.csv}
params:
  tracker.lookahead-time: {min: 0.3, max: 2.5}
  tracker.min-lookahead: {min: 0.2, max: 1}
  tracker.max-lookahead: {min: 1, max: 4}
  tracker.speed: {min: 0.4, max: 1}
objective: {rms: 1, max: 0.25, time: 0.002, energy: 0, unfinished: 10}
algorithm: neldermead
evaluations: 80
