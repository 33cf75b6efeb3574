#!/usr/bin/env bash
# The viewer left open, as users get it (default options: shadows on, compact vertices, 2 frames
# in flight, the procedural sky): FRAMES window frames under Xvfb with the validation layer on and
# the compile counter preloaded. After the warm-up (frame FRAMES/6) the driver must compile no
# shader (docs/robustness.md, "Shader compiles per draw") and resident memory may grow by at most
# LIMIT MiB.
#   window_steady_test.sh VERSOR_VIEW COMPILE_COUNTER FRAMES LIMIT_MIB [VIEWER ARGUMENTS...]
set -uo pipefail
view=$1
counter=$2
frames=$3
limit=$4
shift 4
run() {
  xvfb-run -a -s "-screen 0 1920x1200x24 -nolisten tcp" \
    env LD_PRELOAD="$counter${LD_PRELOAD:+:$LD_PRELOAD}" VERSOR_VALIDATION=on \
    "$view" --window --frames "$frames" "$@" 2>&1
}
out=$(run "$@")
status=$?
if [ "$status" -ne 0 ] && grep -q "Xvfb failed to start\|cannot open display\|no display" <<< "$out"; then
  echo "$out"
  echo "Xvfb did not start (display numbers taken by a parallel run?); trying once more"
  sleep 2
  out=$(run "$@")
  status=$?
fi
echo "$out"
[ "$status" -eq 0 ] || { echo "versor-view exited with $status"; exit 1; }
grep -q "validation: 0 message(s)" <<< "$out" || { echo "validation reported problems"; exit 1; }
grep -q "rendered $frames frames in a window" <<< "$out" || { echo "not $frames frames"; exit 1; }

compiles=$(grep -E "^driver shader compiles: " <<< "$out")
[ -n "$compiles" ] || { echo "no compile count: the compile counter ($counter) was not loaded"; exit 1; }
read -r warm last < <(sed -E 's/^driver shader compiles: ([0-9]+) by frame [0-9]+, ([0-9]+) by frame [0-9]+$/\1 \2/' <<< "$compiles")
if [ "$last" -ne "$warm" ]; then
  echo "the driver compiled $((last - warm)) shader(s) after the warm-up: a uniform value decides a branch"
  exit 1
fi

memory=$(grep -E "^resident memory: " <<< "$out")
[ -n "$memory" ] || { echo "no resident memory report"; exit 1; }
growth=$(sed -E 's/.*\(([+-][0-9.]+) MiB\)$/\1/' <<< "$memory")
if awk -v g="$growth" -v l="$limit" 'BEGIN { exit !(g > l) }'; then
  echo "resident memory grew by $growth MiB after the warm-up (at most $limit MiB)"
  exit 1
fi
echo "steady: no compile after the warm-up, resident memory $growth MiB (at most $limit MiB)"
