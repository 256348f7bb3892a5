# The paper's Table II (Sec. VI, "Timing information"): the average and largest time of each
# stage of a planning cycle on five scenes (the report's "Planner stages" table: a row per scene
# and column, the mean over every cycle and the largest). As published (GHPR visibility, the
# paper's site rule alone) and with our defaults, one spawn each. Times are the machine's: run it
# with nothing else running (`--jobs 1` for the cleanest figures).
kind: run
name: timing
worlds: [worlds/bench/streets.yaml, worlds/bench/alleys.yaml, worlds/bench/courtyard.yaml,
         worlds/bench/square_fountain.yaml, worlds/bench/square_trees.yaml]
planners: [paper]
seeds: [1]
budget: {time_s: 300}
combinations:
  - {planner.visibility: ghpr, planner.min-frontier: 0}
  - {planner.visibility: depth}
