# The paper's Fig. randinit (Sec. VI, "Robustness against random initialization"): coverage
# over time from three random spawns on a narrow-passage scene and a square. The paper's claim:
# different initial locations lead to almost the same speed of coverage. Two columns: the
# method as published (GHPR visibility, the paper's site rule alone) and our defaults.
kind: run
name: randinit
worlds: [worlds/bench/alleys.yaml, worlds/bench/square_fountain.yaml]
planners: [paper]
seeds: [1, 2, 3]
budget: {time_s: 600}
combinations:
  - {planner.visibility: ghpr, planner.min-frontier: 0}
  - {planner.visibility: depth}
