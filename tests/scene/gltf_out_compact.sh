#!/usr/bin/env bash
# versor-convert --gltf-out writes the meshes as the compact stream decodes them (what the GPU
# draws): converting that file again finds its positions and UVs already on the quantization
# grid (0.00 steps off), where a float export is up to half a step off.
#   gltf_out_compact.sh VERSOR_CONVERT MODEL OUT_DIR
set -euo pipefail
convert=$1 model=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
"$convert" "$model" --gltf-out "$out/compact/m.gltf" --quiet > /dev/null
"$convert" "$model" --vertex-format float --gltf-out "$out/float/m.gltf" --quiet > /dev/null
compact=$("$convert" "$out/compact/m.gltf" --stats-json "$out/compact.json" --quiet)
float=$("$convert" "$out/float/m.gltf" --stats-json "$out/float.json" --quiet)
echo "compact export, converted again: $compact"
echo "float export, converted again:   $float"
grep -q "position 0.00 and UV 0.00 quantization steps" <<< "$compact"
grep -q "position 0.50 and UV 0.50 quantization steps" <<< "$float"
echo "ok"
