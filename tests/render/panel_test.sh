#!/usr/bin/env bash
# The viewer's panel and scripted screenshots under Xvfb: a script takes a screenshot of the
# window without the panel, turns the panel on, takes one with it, then presses F12 (a screenshot
# without the panel) and quits. The screenshots without the panel must equal the headless render
# of the same scene and size within the agreement thresholds; the one with the panel must differ;
# the validation layer (with synchronization checks) stays silent.
#   panel_test.sh VERSOR_VIEW VERSOR_DIFF WORK_DIR [VIEWER ARGUMENTS...]
set -uo pipefail
view=$1 diff=$2 work=$3
shift 3
extra=("$@")
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
cat > script.txt <<'SCRIPT'
# seconds action argument
1.0 screenshot plain.png
1.2 panel on
2.5 screenshot with-panel.png
2.7 key F12
3.5 quit
SCRIPT
run() {
  xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" env VERSOR_VALIDATION=sync "$view" "${extra[@]}" --script script.txt --size 480x360 2>&1
}
out=$(run)
status=$?
if [ "$status" -ne 0 ] && grep -q "Xvfb failed to start\|cannot open display\|no display" <<< "$out"; then
  echo "$out"; echo "Xvfb did not start; trying once more"; sleep 2
  out=$(run); status=$?
fi
echo "$out"
[ "$status" -eq 0 ] || { echo "versor-view exited with $status"; exit 1; }
grep -q "validation: 0 message(s)" <<< "$out" || { echo "validation reported problems"; exit 1; }
grep -q "screenshot: with-panel.png (480x360, with the panel)" <<< "$out" || { echo "no screenshot with the panel"; exit 1; }
"$view" "${extra[@]}" --headless --size 480x360 --out headless.png > /dev/null || { echo "the headless render failed"; exit 1; }
"$diff" headless.png plain.png || { echo "the window without the panel is not the headless picture"; exit 1; }
"$diff" headless.png versor-screenshot-1.png || { echo "F12's screenshot is not the headless picture"; exit 1; }
if "$diff" headless.png with-panel.png > /dev/null; then echo "the panel did not show"; exit 1; fi
echo "panel test passed"
