#!/usr/bin/env bash
# The main job: installs what is missing, builds the program, and runs one closed-loop
# scanning trial on the default world (worlds/valley.yaml): the paper's planner and the
# pure-pursuit tracker drive the Husky under the default budget (600 simulated seconds) until no
# visit site is left or the budget cannot pay for the next path. The trial folder
# (runs/valley-trial, or the folder given as the first argument) gets metrics.json,
# timeline.csv, trajectory.tum, map.pcd, plan.csv, sites.csv, snapshots/*.png every 30 s and
# video.mp4 (chase camera, off-screen). An earlier trial folder there is replaced.
# It builds the program alone, in the build folder of the test command (the `ci` preset), which
# then builds only the rest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake --preset ci >/dev/null
cmake --build --preset ci --target autoscan
out=${1:-runs/valley-trial}
./build/ci/app/autoscan run worlds/valley.yaml --out "$out" --force \
  --video "$out/video.mp4" --fps 5 --snapshot-every 30
echo "outputs: $out/metrics.json $out/spec.json $out/timeline.csv $out/trajectory.tum $out/map.pcd" \
  "$out/plan.csv $out/sites.csv $out/snapshots/ $out/video.mp4"
