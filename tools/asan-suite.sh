#!/usr/bin/env bash
# The benchmark suite (worlds/bench, seed 1 each) under AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer (docs/reliability.md#the-suite-under-sanitizers): builds the `asan`
# preset's program, runs `autoscan bench trials` with it, each trial in its own process, and
# collects every sanitizer report in OUT/sanitizers/ (one file per process that had one). Leaks
# of Mesa's software GL driver are suppressed (tools/lsan.supp); nothing else is. Prints the
# suite's table, then the reports' count; exit code 1 when there is any.
# Usage: bash tools/asan-suite.sh [BUDGET_S (default 60)] [OUT (default runs/asan-suite)]
set -euo pipefail
cd "$(dirname "$0")/.."
budget=${1:-60}
out=${2:-runs/asan-suite}
bash tools/setup.sh
cmake --preset asan >/dev/null
cmake --build --preset asan --target autoscan
rm -rf "$out"
mkdir -p "$out/sanitizers"
reports=$(cd "$out/sanitizers" && pwd)
# A zero means something only where LeakSanitizer works (it does not under ptrace, in some
# containers): a deliberate leak must be reported first.
probe=$(mktemp -d)
printf '#include <stdlib.h>\nint main(void) { return malloc(77) == 0; }\n' >"$probe/leak.c"
cc -fsanitize=address "$probe/leak.c" -o "$probe/leak"
ASAN_OPTIONS="log_path=$probe/report:detect_leaks=1" "$probe/leak" || true
if ! grep -qs "detected memory leaks" "$probe"/report.*; then
  echo "asan suite: LeakSanitizer reports nothing of a deliberate leak here: results would mean nothing" >&2
  exit 1
fi
rm -rf "$probe"
export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:abort_on_error=0"
export LSAN_OPTIONS="suppressions=$PWD/tools/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
status=0
# One thread a trial: the results do not depend on it, and the run leaves a core to other work.
build/asan/app/autoscan bench trials --seeds 1 --threads 1 --budget-s "$budget" \
  --out "$out/trials" --force || status=$?
count=$(find "$reports" -type f | wc -l)
echo "asan suite: bench trials exit code $status; $count sanitizer reports in $reports"
# Exit code 3 is a trial that ended abnormally (the table says which): not a sanitizer finding.
if [ "$count" -gt 0 ] || { [ "$status" -ne 0 ] && [ "$status" -ne 3 ]; }; then
  exit 1
fi
