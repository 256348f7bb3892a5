# The paper's Fig. ablation (a) (Sec. VI, "Study on key parameters"): scanning efficiency for a
# LiDAR viewing distance of 30, 60, 100 and 200 m (the paper: S-scene 8). Here on the fountain
# square with the Pandar40P, its max_range set per trial (`sensor.max-range`) and coverage
# counted within that range (`metrics.coverage-range`). The paper's claim: the viewing distance
# has little effect, as the method only considers the points within its planning range. As
# published (GHPR visibility, the paper's site rule alone) and with our defaults, one spawn.
kind: run
name: viewdist
worlds: [worlds/bench/square_fountain.yaml]
planners: [paper]
seeds: [1]
budget: {time_s: 300}
combinations:
  - {planner.visibility: ghpr, planner.min-frontier: 0, sensor.max-range: 30, metrics.coverage-range: 30}
  - {planner.visibility: ghpr, planner.min-frontier: 0, sensor.max-range: 60, metrics.coverage-range: 60}
  - {planner.visibility: ghpr, planner.min-frontier: 0, sensor.max-range: 100, metrics.coverage-range: 100}
  - {planner.visibility: ghpr, planner.min-frontier: 0, sensor.max-range: 200, metrics.coverage-range: 200}
  - {planner.visibility: depth, sensor.max-range: 30, metrics.coverage-range: 30}
  - {planner.visibility: depth, sensor.max-range: 60, metrics.coverage-range: 60}
  - {planner.visibility: depth, sensor.max-range: 100, metrics.coverage-range: 100}
  - {planner.visibility: depth, sensor.max-range: 200, metrics.coverage-range: 200}
