#!/usr/bin/env bash
# Runs every spec of experiments/paper and its report: OUT/<spec>/ and OUT/<spec>/report/.
# Usage: bash experiments/paper/run-all.sh [OUT] [experiment run options, e.g. --jobs 2 or
# --slurm --partition short]. OUT defaults to runs/paper. A second call finishes what is missing.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-runs/paper}"
[[ $# -gt 0 ]] && shift
autoscan="${AUTOSCAN:-$here/../../build/ci/app/autoscan}"
[[ -x "$autoscan" ]] || { echo "run-all.sh: $autoscan not built; run bash tools/demo.sh or set AUTOSCAN" >&2; exit 2; }
status=0
for spec in timing comparison quality curvature param viewdist randinit ablation; do
  echo "== $spec" >&2
  start=$SECONDS
  "$autoscan" experiment run "$here/$spec.yaml" --out "$out/$spec" "$@" || status=$?
  if [[ -f "$out/$spec/index.csv" ]]; then  # not after --dry-run
    "$autoscan" experiment report "$out/$spec" >/dev/null || status=$?
  fi
  echo "== $spec: $((SECONDS - start)) s" >&2
done
exit "$status"
