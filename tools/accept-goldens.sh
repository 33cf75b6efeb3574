#!/usr/bin/env bash
# Accepts the actual images of failed or new golden-image tests as the new goldens.
# Look at every image first (build/test-output/golden/NAME.actual.png and NAME.diff.png), and keep
# tests/golden/README.md true about what each golden must show.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
output=${1:-$root/build/test-output/golden}
shopt -s nullglob
accepted=0
for actual in "$output"/*.actual.png; do
  name=$(basename "$actual" .actual.png)
  cp "$actual" "$root/tests/golden/$name.png"
  echo "accepted tests/golden/$name.png"
  accepted=$((accepted + 1))
done
if [ "$accepted" -eq 0 ]; then
  echo "nothing to accept: no $output/*.actual.png (golden tests keep them only when they fail)"
fi
