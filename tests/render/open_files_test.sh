#!/usr/bin/env bash
# Files opened in the viewer's window under Xvfb, as a user drops them: a damaged file shows its
# error and keeps the scene (the window is still the headless picture of the built-in scene), a
# good one replaces it (the window is then the headless picture of that file), and a file that
# changes on disk is read again, an .hdr file relights the scene; the recent-files list remembers what was opened; validation
# (with synchronization checks) stays silent.
#   open_files_test.sh VERSOR_VIEW VERSOR_DIFF WORK_DIR GOOD.glb OTHER.glb
set -uo pipefail
view=$1 diff=$2 work=$3 good=$4 other=$5
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
# Cut in half: its GLB header then claims more bytes than the file holds.
head -c $(( $(stat -c %s "$good") / 2 )) "$good" > damaged.glb
cp "$good" changing.glb
# A 4 x 2 Radiance HDR image of one warm colour (flat RGBE scanlines), to relight the scene.
{ printf '#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n'
  for _ in 1 2 3 4 5 6 7 8; do printf '\xc0\x60\x20\x81'; done; } > warm.hdr
cat > script.txt <<SCRIPT
0.5 open damaged.glb
1.0 screenshot after-damaged.png
1.1 open changing.glb
1.2 screenshot opened.png
6.0 screenshot reloaded.png
6.1 open warm.hdr
6.2 screenshot relit.png
6.3 quit
SCRIPT
export XDG_CONFIG_HOME="$work/config"
# Once the viewer has shown it (its screenshot is written), the opened file changes on disk.
( for _ in $(seq 600); do [ -f opened.png ] && break; sleep 0.1; done
  sleep 0.5; cp "$other" changing.glb.new && mv changing.glb.new changing.glb ) &
out=$(xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp" env VERSOR_VALIDATION=sync "$view" --script script.txt --size 320x240 2>&1)
status=$?
wait
echo "$out"
[ "$status" -eq 0 ] || { echo "versor-view exited with $status"; exit 1; }
grep -q "validation: 0 message(s)" <<< "$out" || { echo "validation reported problems"; exit 1; }
grep -q "could not open: damaged.glb: .*(the previous scene stays)" <<< "$out" || { echo "the damaged file's error was not shown"; exit 1; }
[ "$(grep -c "opened changing.glb" <<< "$out")" -ge 2 ] || { echo "the changed file was not read again"; exit 1; }
"$view" --headless --size 320x240 --out default.png > /dev/null || exit 1
"$view" "$good" --headless --size 320x240 --out good.png > /dev/null || exit 1
"$diff" default.png after-damaged.png || { echo "the damaged file changed the scene"; exit 1; }
"$diff" good.png opened.png || { echo "the opened file is not drawn as headless draws it"; exit 1; }
if "$diff" opened.png reloaded.png > /dev/null; then echo "the reloaded file did not change the picture"; exit 1; fi
grep -q "environment: warm.hdr" <<< "$out" || { echo "the HDR file did not relight the scene"; exit 1; }
if "$diff" reloaded.png relit.png > /dev/null; then echo "the new environment did not change the picture"; exit 1; fi
grep -q "changing.glb" config/versor/recent-files || { echo "the recent files do not list it"; exit 1; }
echo "open files test passed"
