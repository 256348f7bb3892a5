# The paper's Fig. curvature (Sec. VI, "Path smoothness"): the integrated curvature of the driven
# path over the distance travelled, on three scenes (the paper: S-scenes 1, 2 and 6), the full
# method beside it without phi_d, without phi_m and without the path refinement. The paper's
# claim: curvature accumulates slowly; phi_d has the larger influence on smoothness; the
# refinement costs some. As published (GHPR visibility, the paper's site rule alone) and with our
# defaults, one spawn each.
kind: run
name: curvature
worlds: [worlds/bench/square_fountain.yaml, worlds/bench/streets.yaml,
         worlds/bench/courtyard.yaml]
planners: [paper]
seeds: [1]
budget: {time_s: 300}
combinations:
  - {planner.visibility: ghpr, planner.min-frontier: 0}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.phi-d: 0}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.phi-m: 0}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.refine: 0}
  - {planner.visibility: depth}
  - {planner.visibility: depth, planner.phi-d: 0}
  - {planner.visibility: depth, planner.phi-m: 0}
  - {planner.visibility: depth, planner.refine: 0}
