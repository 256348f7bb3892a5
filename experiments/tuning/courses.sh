#!/usr/bin/env bash
# Both trackers on every course of worlds/tuning/courses.csv, into OUT/SETTING/WORLD-PATH/ track
# folders and a table OUT/table.md:
#   bash experiments/tuning/courses.sh compare OUT PURE_PURSUIT_BEST.yaml STANLEY_BEST.yaml
#     each tracker with its defaults and with the params a tuning run found (the best.yaml of
#     `autoscan tune experiments/tuning/{pure-pursuit,stanley}.yaml`);
#   bash experiments/tuning/courses.sh rates OUT
#     each tracker's defaults at 240 (the default), 480 and 1000 Hz of physics.
set -euo pipefail
usage="usage: $0 compare OUT PURE_PURSUIT_BEST.yaml STANLEY_BEST.yaml | rates OUT"
mode=${1:-}
case "$mode" in
  compare) [ $# -eq 4 ] || { echo "$usage" >&2; exit 2; } ;;
  rates) [ $# -eq 2 ] || { echo "$usage" >&2; exit 2; } ;;
  *) echo "$usage" >&2; exit 2 ;;
esac
out=$2
here=$(cd "$(dirname "$0")/../.." && pwd)
autoscan=${AUTOSCAN:-$here/build/ci/app/autoscan}
declare -A settings
if [ "$mode" = compare ]; then
  for f in "$3" "$4"; do [ -f "$f" ] || { echo "$0: $f: file not found" >&2; exit 2; }; done
  settings=([pure-pursuit-default]="--tracker pure-pursuit"
            [pure-pursuit-tuned]="--tracker-params $3"
            [stanley-default]="--tracker stanley"
            [stanley-tuned]="--tracker-params $4")
else
  for tracker in pure-pursuit stanley; do
    for hz in 240 480 1000; do settings[$tracker-$hz]="--tracker $tracker --physics-hz $hz"; done
  done
fi
mkdir -p "$out"
tail -n +3 "$here/worlds/tuning/courses.csv" | while IFS=, read -r world path; do
  world_file=$here/worlds/tuning/$world.yaml
  [ -f "$world_file" ] || world_file=$here/worlds/$world.yaml
  for setting in "${!settings[@]}"; do
    # exit code 3 (did not arrive) is a result here, not a failure
    # shellcheck disable=SC2086
    "$autoscan" track "$world_file" --path "$here/worlds/paths/$path.csv" --quiet --force \
      --out "$out/$setting/$world-$path" ${settings[$setting]} || [ $? -eq 3 ]
  done
done
python3 "$here/experiments/tuning/courses_table.py" "$mode" "$out" \
  "$here/worlds/tuning/courses.csv" > "$out/table.md"
cat "$out/table.md"
