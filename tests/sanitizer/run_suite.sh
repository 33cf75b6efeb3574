#!/usr/bin/env bash
# Runs the test suite of the sanitizer build (preset asan: AddressSanitizer, LeakSanitizer and
# UndefinedBehaviorSanitizer) with the settings it needs:
#   tests/sanitizer/run_suite.sh [ctest options]
# The Vulkan loader unloads the driver and the validation layer at vkDestroyInstance, after which a
# leak report could not say which library a leak is in; preloading them keeps them loaded, so that
# lsan.supp can name them and every other leak fails its test.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
icd=$(ls /usr/share/vulkan/icd.d/lvp_icd.*.json 2>/dev/null | head -1)
[ -n "$icd" ] || { echo "run_suite.sh: lavapipe (mesa-vulkan-drivers) is not installed" >&2; exit 1; }
driver=$(sed -n 's/.*"library_path": *"\([^"]*\)".*/\1/p' "$icd")
export LD_PRELOAD="$driver:libVkLayer_khronos_validation.so"
export ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=1:strict_string_checks=1
export LSAN_OPTIONS=suppressions=$root/tests/sanitizer/lsan.supp
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
exec ctest --preset asan "$@"
