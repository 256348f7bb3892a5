#!/usr/bin/env bash
# The main job: installs what is missing, builds the release preset, and has the Husky drive a
# scripted loop on the default world (worlds/valley.yaml). Outputs go to runs/valley-demo (or
# the folder given as the first argument): trajectory.tum, timeline.csv, metrics.json,
# snapshots/*.png every 10 s, and a chase-camera video next to the folder (runs/valley-demo.mp4).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
out=${1:-runs/valley-demo}
# Open loop, about 57 s: forward, two commanded right half-circles (radius 4 m) with a straight
# between, a turn in place, stop. Skid steer under-turns on arcs (85-90 % of the commanded yaw
# rate on flat ground, less on slopes), so the loop does not close: closing it is the tracker's job.
course="0.8,0,5;0.8,-0.2,15.7;0.8,0,10;0.8,-0.2,15.7;0.8,0,5;0,0.8,4;0,0,1"
./build/release/app/autoscan drive worlds/valley.yaml --cmd "$course" --out "$out" --overwrite \
  --video "$out.mp4" --snapshot-every 10
echo "outputs: $out/trajectory.tum $out/timeline.csv $out/metrics.json $out/snapshots/ $out.mp4"
