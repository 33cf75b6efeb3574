#!/usr/bin/env bash
# Builds the fuzz targets with clang (preset `fuzz`, tree build-fuzz/) and runs each for a bounded
# time on a seed corpus of real files. Fails when a fuzzer finds a crash, a leak, a sanitizer
# report or a timeout; the reproducer is left in build-fuzz/findings/.
#   tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET]
# The suite runs it with a fixed seed (VERSOR_FUZZ_SEED, default 1) so that CI explores the same
# inputs first each time; VERSOR_FUZZ_SEED=0 lets libFuzzer pick a new seed, for longer hunts.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-30}
seed=${VERSOR_FUZZ_SEED:-1}
cd "$root"
# The shared models are the seeds: without their folder the run skips (tests/support/assets.sh).
source "$root/tests/support/assets.sh"
versor_require_assets_folder
cmake --preset fuzz > build-fuzz.log 2>&1 || { cat build-fuzz.log; exit 1; }
cmake --build --preset fuzz --target fuzz_gltf_import fuzz_vsr_load >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
rm -f build-fuzz.log

work=build-fuzz/work
# Each run reports its own findings (an earlier run reported its own).
rm -rf "$work" build-fuzz/findings && mkdir -p "$work/gltf" "$work/vsr" build-fuzz/findings
# Seeds: the shared .glb models and small self-contained .gltf files; .vsr files converted from them.
find "$versor_assets" -name '*.glb' -size -400k -exec cp {} "$work/gltf/" \;
[ -n "$(ls "$work/gltf")" ] || { echo "no seed models copied from $versor_assets" >&2; exit 1; }
for f in /usr/share/assimp/models/glTF2/BoxTextured-glTF-Embedded/BoxTextured.gltf; do
  [ -f "$f" ] && cp "$f" "$work/gltf/embedded.gltf"
done
if [ -x build/bin/versor-convert ]; then
  for f in "$work"/gltf/*.glb; do
    build/bin/versor-convert "$f" -o "$work/vsr/$(basename "$f" .glb).vsr" --quiet > /dev/null 2>&1 || true
  done
fi
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
for target in fuzz_gltf_import:gltf fuzz_vsr_load:vsr; do
  name=${target%%:*}
  corpus=$work/${target##*:}
  echo "== $name for ${seconds}s on $(ls "$corpus" | wc -l) seeds"
  status=0
  build-fuzz/bin/$name "$corpus" -seed="$seed" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -artifact_prefix=build-fuzz/findings/$name- -print_final_stats=1 > "$work/$name.log" 2>&1 || status=$?
  grep -E 'stat::number_of_executed_units|ERROR|SUMMARY|Done' "$work/$name.log" || true
  if ls build-fuzz/findings/$name-* > /dev/null 2>&1; then
    echo "$name found a problem: $(ls build-fuzz/findings/$name-*)"
    exit 1
  fi
  # A fuzzer that did not start, died without a reproducer or ran nothing is a failure too.
  units=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$name.log" | tail -1)
  if [ "$status" -ne 0 ] || [ -z "$units" ] || [ "$units" -eq 0 ]; then
    echo "$name failed (exit status $status, ${units:-no} inputs run):"
    tail -20 "$work/$name.log"
    exit 1
  fi
done
echo "== fuzzers found nothing"
