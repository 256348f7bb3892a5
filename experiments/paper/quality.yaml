# The paper's Fig. quality (a) and (c) (Sec. VI, "Coverage completeness", "Scanning accuracy"):
# coverage and the map's Hausdorff distance over time, the paper's method against greedy
# next-site selection, Fermat-spiral coverage and the method without its path refinement (Sec.
# V). On a scene of streets and building blocks, two spawns. The paper's method and its ablation
# as published (GHPR visibility, the paper's site rule alone) and with our defaults.
kind: run
name: quality
worlds: [worlds/bench/streets.yaml]
seeds: [1, 2]
budget: {time_s: 300}
combinations:
  - {planner: paper, planner.visibility: ghpr, planner.min-frontier: 0}
  - {planner: paper, planner.visibility: ghpr, planner.min-frontier: 0, planner.refine: 0}
  - {planner: paper}
  - {planner: paper, planner.refine: 0}
  - {planner: greedy}
  - {planner: fermat-spiral}
