#!/usr/bin/env bash
# Draws the documentation's diagrams from their committed Graphviz sources:
# docs/images/NAME.dot -> docs/images/NAME.svg.  --check: draw into a temporary folder and fail
# (exit 1, naming the file) when a committed picture differs from its source's drawing.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
command -v dot > /dev/null || { echo "draw-diagrams.sh: Graphviz's dot is not installed (tools/setup.sh installs it)" >&2; exit 2; }
check=false
[ "${1:-}" = "--check" ] && check=true
status=0
for source in "$root"/docs/images/*.dot; do
  picture="${source%.dot}.svg"
  if $check; then
    drawn=$(mktemp)
    dot -Tsvg "$source" -o "$drawn"
    if ! cmp -s "$drawn" "$picture"; then
      echo "$picture is not what $source draws: run tools/draw-diagrams.sh" >&2
      status=1
    fi
    rm -f "$drawn"
  else
    dot -Tsvg "$source" -o "$picture"
    echo "drew $picture"
  fi
done
exit $status
