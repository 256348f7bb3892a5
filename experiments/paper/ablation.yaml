# The paper's Fig. ablation (b) (Sec. VI, "Ablation study"): coverage over time without the
# distance-based explorability phi_d and without the medial-based phi_m, beside the full
# method, on a square (the paper's S-scene 1 has streets and a fountain square). The paper's
# claim: without phi_d coverage rises slower to a lower value; without phi_m the robot keeps to
# the walls; both terms are needed. As published (GHPR visibility, the paper's site rule alone)
# and with our defaults (depth-buffer visibility, frontier reward).
kind: run
name: ablation
worlds: [worlds/bench/square_fountain.yaml]
planners: [paper]
seeds: [1, 2, 3]
budget: {time_s: 600}
combinations:
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.phi-d: 1, planner.phi-m: 1}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.phi-d: 0, planner.phi-m: 1}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.phi-d: 1, planner.phi-m: 0}
  - {planner.phi-d: 1, planner.phi-m: 1}
  - {planner.phi-d: 0, planner.phi-m: 1}
  - {planner.phi-d: 1, planner.phi-m: 0}
