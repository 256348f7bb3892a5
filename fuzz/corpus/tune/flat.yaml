tracker: stanley
training:
  - {world: worlds/flat.yaml, path: worlds/paths/dogleg.csv}
held_out:
  - {world: worlds/flat.yaml, path: worlds/paths/circle2.csv}
params:
  stanley.gain: {min: 0.5, max: 4}
  stanley.heading-gain: {min: 1, max: 8}
fixed: {stanley.speed: 0.8}
objective: {rms: 1, max: 0.25, time: 0.002, energy: 0, unfinished: 10}
algorithm: neldermead
evaluations: 20
