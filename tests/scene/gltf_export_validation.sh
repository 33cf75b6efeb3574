#!/usr/bin/env bash
# Converts every shared asset model to processed glTF with versor-convert --gltf-out and checks
# each output with the Khronos glTF validator: any validator error fails the test.
#   gltf_export_validation.sh VERSOR_CONVERT OUTPUT_DIR
set -euo pipefail
convert=$1
out=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
source "$root/tests/support/assets.sh"
validator=$root/tools/gltf-validator/validate.mjs
if [ ! -d "$root/tools/gltf-validator/node_modules/gltf-validator" ]; then
  echo "the glTF validator is not installed: run tools/setup.sh (npm ci in tools/gltf-validator)" >&2
  exit 1
fi
versor_require_assets_folder
rm -rf "$out" && mkdir -p "$out"
failures=0 count=0
while IFS= read -r model; do
  name=$(basename "${model%.*}")
  "$convert" "$model" --gltf-out "$out/$name/$name.gltf" --quiet > /dev/null
  if ! node "$validator" "$out/$name/$name.gltf"; then failures=$((failures + 1)); fi
  count=$((count + 1))
done < <(find "$versor_assets" \( -name '*.gltf' -o -name '*.glb' \) | sort)
echo "$count models converted and validated, $failures with errors"
[ "$failures" -eq 0 ] && [ "$count" -gt 0 ]
