#!/usr/bin/env bash
# Fuzzes every parser of a user's file with libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer (docs/reliability.md): builds the fuzz preset (clang), then runs each
# target of fuzz/fuzz_targets.cpp for 10^6 executions or SECONDS (default 600), whichever comes
# first, starting from fuzz/corpus/NAME/. New inputs collect in build/fuzz/corpus/NAME/, a
# finding (crash, hang, sanitizer report, an exception other than the one-line InputError) in
# build/fuzz/findings/NAME/; copy it into fuzz/corpus/NAME/finding-WHAT once fixed, where the
# normal test command replays it. Prints a line per target; exit code 1 when any found something.
# Usage: bash tools/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
missing=()
for p in clang libfuzzer-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "autoscan fuzz: installing ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"
fi
bash tools/setup.sh
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for d in fuzz/corpus/*/; do targets+=("$(basename "$d")"); done
fi
# ASan's leak check at exit would report the libraries' one-time allocations (Mesa's, as in
# tools/lsan.supp); libFuzzer checks for leaks per input itself.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
found=0
printf '%-18s %12s %10s %s\n' target executions seconds findings
for t in "${targets[@]}"; do
  corpus=build/fuzz/corpus/$t findings=build/fuzz/findings/$t
  mkdir -p "$corpus" "$findings"
  log=build/fuzz/$t.log
  start=$(date +%s)
  touch "$log.start"
  status=0
  # -timeout: an input that takes 20 s is a hang, and a finding too.
  AUTOSCAN_FUZZ_TARGET=$t build/fuzz/fuzz/autoscan_fuzz -runs=1000000 -timeout=20 \
    -max_total_time="$seconds" -artifact_prefix="$findings/" -print_final_stats=1 \
    "$corpus" "fuzz/corpus/$t" >"$log" 2>&1 || status=$?
  runs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || echo "?")
  count=$(find "$findings" -type f -newer "$log.start" | wc -l)  # this run's
  printf '%-18s %12s %10s %s\n' "$t" "$runs" "$(($(date +%s) - start))" "$count"
  if [ "$status" -ne 0 ] || [ "$count" -gt 0 ]; then
    found=1
    echo "  see $log and $findings/" >&2
  fi
done
exit $found
