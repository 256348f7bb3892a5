# A small sweep to try the experiment machinery (docs/experiments.md): the paper's planner and
# frontier exploration on a narrow-passage scene and a square, two drawn spawns each, two
# minutes of simulated time per trial. About 1.5 min with --jobs 2 on 2 cores.
kind: run
name: example
worlds: [worlds/bench/alleys.yaml, worlds/bench/square_fountain.yaml]
planners: [paper, frontier]
seeds: [1, 2]
budget: {time_s: 120}
