#!/usr/bin/env bash
# The viewer in a real window under Xvfb: it starts, renders frames, switches to the deferred
# pipeline, follows a resize to 400x300 (new G-buffer), survives a minimise and restore, switches
# back to forward, quits, and the validation layer (with synchronization checks)
# stays silent. With a MODEL (an animated skinned glTF file), it also plays the model's first
# animation with compute skinning every frame. Further arguments go to the viewer (for example
# --particles or --fur, which then must be stepped and drawn every frame).
#   window_test.sh VERSOR_VIEW [MODEL|""] [VIEWER ARGUMENTS...]
set -uo pipefail
view=$1
model=${2:-}
shift $(( $# < 2 ? $# : 2 ))
extra=("$@")
run() {
  xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" env VERSOR_VALIDATION=sync "$view" $model "${extra[@]}" --exercise-window --size 640x480 2>&1
}
out=$(run)
status=$?
if [ "$status" -ne 0 ] && grep -q "Xvfb failed to start\|cannot open display\|no display" <<< "$out"; then
  echo "$out"
  echo "Xvfb did not start (display numbers taken by a parallel run?); trying once more"
  sleep 2
  out=$(run)
  status=$?
fi
echo "$out"
[ "$status" -eq 0 ] || { echo "versor-view exited with $status"; exit 1; }
grep -q "swapchain 400x300" <<< "$out" || { echo "the resize to 400x300 was not followed"; exit 1; }
grep -q "pipeline: deferred" <<< "$out" || { echo "the switch to deferred did not happen"; exit 1; }
grep -q "pipeline: forward" <<< "$out" || { echo "the switch back to forward did not happen"; exit 1; }
grep -q "rendered 3[0-9] frames in a window" <<< "$out" || { echo "fewer frames than the script renders"; exit 1; }
grep -q "validation: 0 message(s)" <<< "$out" || { echo "validation reported problems"; exit 1; }
if [[ " ${extra[*]-} " == *" --particles "* ]]; then
  # The script's frames at a fixed 1/30 s: about 36 of them, 60 steps a second.
  grep -Eq "particles: [0-9]+ steps to 1\.[0-9]+ s" <<< "$out" || { echo "the particles were not stepped"; exit 1; }
fi
if [[ " ${extra[*]-} " == *" --fur "* ]]; then
  grep -Eq "fur: [0-9]+ strands x [0-9]+ segments, [0-9]+ steps to 1\.[0-9]+ s" <<< "$out" || { echo "the fur was not stepped"; exit 1; }
fi
if [ -n "$model" ]; then
  grep -q "played animation .* to 1\.0[0-9] s" <<< "$out" || { echo "the animation did not play"; exit 1; }
fi
