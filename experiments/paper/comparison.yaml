# The paper's Fig. comparison (Sec. VI, "Comparison"): coverage over time of its method against
# frontier exploration, a random walk and Fermat-spiral coverage (the paper: S-scene 3). Here on
# a narrow-passage scene and a square, two spawns each. The paper's method twice: as published
# (GHPR visibility, the paper's site rule alone) and with our defaults.
kind: run
name: comparison
worlds: [worlds/bench/alleys.yaml, worlds/bench/square_fountain.yaml]
seeds: [1, 2]
budget: {time_s: 300}
combinations:
  - {planner: paper, planner.visibility: ghpr, planner.min-frontier: 0}
  - {planner: paper}
  - {planner: frontier}
  - {planner: random-walk}
  - {planner: fermat-spiral}
