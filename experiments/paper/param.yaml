# The paper's Fig. param (Sec. VI, "Study on key parameters"): coverage over time for (a) the
# NMS radius r_n in {3, 4.5, 6, 7.5, 9} m with sigma = 12 m and (b) sigma in {6, 9, 12, 15, 18} m
# with r_n = 0.5 sigma (the paper: S-scene 6). Here on the courtyard scene, one spawn. The
# paper's claim: a small sigma scans in more detail but covers slowly; a small r_n covers small
# geometry at the cost of speed, a large one misses branches; sigma = 12 m and r_n = 6 m are a
# good trade-off. As published (GHPR visibility, the paper's site rule alone) and with our
# defaults (whose frontier reward radius stays at 6 m).
kind: run
name: param
worlds: [worlds/bench/courtyard.yaml]
planners: [paper]
seeds: [1]
budget: {time_s: 300}
combinations:
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 12, planner.nms-radius: 3}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 12, planner.nms-radius: 4.5}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 12, planner.nms-radius: 6}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 12, planner.nms-radius: 7.5}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 12, planner.nms-radius: 9}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 6, planner.nms-radius: 3}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 9, planner.nms-radius: 4.5}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 15, planner.nms-radius: 7.5}
  - {planner.visibility: ghpr, planner.min-frontier: 0, planner.sigma: 18, planner.nms-radius: 9}
  - {planner.visibility: depth, planner.sigma: 12, planner.nms-radius: 3}
  - {planner.visibility: depth, planner.sigma: 12, planner.nms-radius: 4.5}
  - {planner.visibility: depth, planner.sigma: 12, planner.nms-radius: 6}
  - {planner.visibility: depth, planner.sigma: 12, planner.nms-radius: 7.5}
  - {planner.visibility: depth, planner.sigma: 12, planner.nms-radius: 9}
  - {planner.visibility: depth, planner.sigma: 6, planner.nms-radius: 3}
  - {planner.visibility: depth, planner.sigma: 9, planner.nms-radius: 4.5}
  - {planner.visibility: depth, planner.sigma: 15, planner.nms-radius: 7.5}
  - {planner.visibility: depth, planner.sigma: 18, planner.nms-radius: 9}
