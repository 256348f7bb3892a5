# Stanley's gains and speed tuned on four courses of worlds/tuning (and hills), scored again on
# four others: `autoscan tune experiments/tuning/stanley.yaml --out runs/tune-stanley`.
name: stanley
tracker: stanley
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
  stanley.gain: {min: 0.3, max: 6}
  stanley.softening: {min: 0.05, max: 2}
  stanley.heading-gain: {min: 1, max: 10}
  stanley.speed: {min: 0.4, max: 1}
objective: {rms: 1, max: 0.25, time: 0.002, energy: 0, unfinished: 10}
algorithm: neldermead
evaluations: 80
