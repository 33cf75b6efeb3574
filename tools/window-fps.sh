#!/usr/bin/env bash
# Frames per second of versor-view in a window (under Xvfb when there is no display) with 1 and
# with 2 frames in flight, median of three runs of 100 frames each, for each scene given (none:
# the built-in default scene; a scene may carry viewer options, e.g. "Avocado.gltf --grid 32").
# Prints a Markdown table.
#   tools/window-fps.sh [--size WxH] [--frames N] [--runs N] [--view VERSOR_VIEW] [MODEL...]
# --frames and --runs set the frames of a run (100) and the runs whose median is taken (3);
# --view another build's viewer, to compare builds on the same machine.
set -euo pipefail
cd "$(dirname "$0")/.."
view=build/bin/versor-view
size=1280x720
frames=100
runs=3
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --view) view=$2; shift 2 ;;
    *) break ;;
  esac
done
[ -x "$view" ] || { echo "window-fps: build first ($view is missing)" >&2; exit 1; }
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=("")
run_window() {
  if [ -n "${DISPLAY:-}" ]; then "$@"; else xvfb-run -a -s "-screen 0 1920x1080x24 -nolisten tcp" "$@"; fi
}
fps() {  # scene, frames in flight
  local results=()
  for _ in $(seq "$runs"); do
    local out
    out=$(run_window "$view" $1 --window --size "$size" --frames "$frames" --frames-in-flight "$2" 2>&1) ||
      { echo "$out" >&2; echo "window-fps: versor-view failed" >&2; exit 1; }
    results+=("$(sed -n 's/^\([0-9.]*\) frames per second.*/\1/p' <<< "$out")")
  done
  printf "%s\n" "${results[@]}" | sort -g | sed -n "$(( (${#results[@]} + 1) / 2 ))p"
}
echo "| scene | size | 1 in flight (fps) | 2 in flight (fps) | 2 / 1 |"
echo "|---|---|---|---|---|"
for scene in "${scenes[@]}"; do
  one=$(fps "$scene" 1)
  two=$(fps "$scene" 2)
  name=default
  # A model's file name and the options after it; options alone: the default scene with them.
  if [ -n "$scene" ]; then
    first=${scene%% *}
    rest=${scene#"$first"}
    if [[ "$first" == --* ]]; then name="default $scene"; else name="$(basename -- "$first")$rest"; fi
  fi
  echo "| $name | $size | $one | $two | $(awk -v a="$one" -v b="$two" 'BEGIN { printf "%.2f", b / a }') |"
done
