#!/usr/bin/env bash
# Frames per second of versor-view in a window (under Xvfb when there is no display) with 1 and
# with 2 frames in flight, median of three runs of 100 frames each, for each scene given (none:
# the built-in default scene; a scene may carry viewer options, e.g. "Avocado.gltf --grid 32").
# Prints a Markdown table.
#   tools/window-fps.sh [--size WxH] [MODEL...]
set -euo pipefail
cd "$(dirname "$0")/.."
view=build/bin/versor-view
[ -x "$view" ] || { echo "window-fps: build first ($view is missing)" >&2; exit 1; }
size=1280x720
if [ "${1:-}" = "--size" ]; then size=$2; shift 2; fi
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("")
run_window() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp" "$@"; fi
}
fps() {  # scene, frames in flight
  local runs=()
  for _ in 1 2 3; do
    local out
    out=$(run_window "$view" $1 --window --size "$size" --frames 100 --frames-in-flight "$2" 2>&1) ||
      { echo "$out" >&2; echo "window-fps: versor-view failed" >&2; exit 1; }
    runs+=("$(sed -n 's/^\([0-9.]*\) frames per second.*/\1/p' <<< "$out")")
  done
  printf '%s\n' "${runs[@]}" | sort -g | sed -n 2p
}
echo "| scene | size | 1 in flight (fps) | 2 in flight (fps) | 2 / 1 |"
echo "|---|---|---|---|---|"
for scene in "${scenes[@]}"; do
  one=$(fps "$scene" 1)
  two=$(fps "$scene" 2)
  name=default
  [ -z "$scene" ] || name=$(basename "$scene")
  echo "| $name | $size | $one | $two | $(awk -v a="$one" -v b="$two" 'BEGIN { printf "%.2f", b / a }') |"
done
