#!/usr/bin/env bash
# Sets Versor up on Debian 12 and runs one job:
#   tools/setup.sh render   install what is missing, build, render the default scene to versor.png
#   tools/setup.sh test     install what is missing, build, run the whole test suite, then
#                           again built with sanitizers (ASan, LSan, UBSan)
# Run as root (or with sudo available) on a fresh machine; later runs skip what is done.
set -euo pipefail

job=${1:-render}
case "$job" in
  render | test) ;;
  -h | --help)
    sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
  *)
    echo "setup.sh: unknown job '$job' (render or test)" >&2
    exit 1
    ;;
esac

root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

# Everything the build, the tests and the tools use, all from Debian 12 (see third_party_notes.md).
packages=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libimgui-dev              # the viewer's panel
  libmeshoptimizer-dev libdraco-dev  # compressed glTF (EXT_/KHR_meshopt, KHR_draco)
  libwebp-dev               # EXT_texture_webp
  libgtest-dev libbenchmark-dev
  gltfpack                  # quantized and compressed copies of the models in the tests
  xvfb xauth
  clang libclang-rt-14-dev  # the libFuzzer targets
  assimp-testmodels         # malformed glTF files for the bad-input tests
  graphviz                  # docs/architecture.md's data-flow picture, drawn from its source
)
# Node.js runs the Khronos glTF validator in the tests; a machine may have it from elsewhere.
command -v node > /dev/null || packages+=(nodejs)
command -v npm > /dev/null || packages+=(npm)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "== installing ${#missing[@]} missing package(s): ${missing[*]}"
  sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null; then
      sudo=(sudo)
    else
      echo "setup.sh: these packages are missing and installing them needs root: ${missing[*]}" >&2
      exit 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "== all ${#packages[@]} packages are installed"
fi

if [ ! -d tools/gltf-validator/node_modules/gltf-validator ]; then
  echo "== installing the Khronos glTF validator (npm, pinned in tools/gltf-validator/package-lock.json)"
  npm ci --prefix tools/gltf-validator --no-audit --no-fund --loglevel=error
fi

echo "== configuring and building (preset default: Release with tests, binaries in build/bin)"
cmake --preset default
cmake --build --preset default -j "$(nproc)"

case "$job" in
  render)
    echo "== rendering the built-in default scene"
    ./build/bin/versor-view --headless
    ;;
  test)
    echo "== running the test suite on lavapipe with the validation layer on"
    start=$(date +%s)
    status=0
    ctest --preset default || status=$?
    echo "== test suite took $(($(date +%s) - start)) s"
    # The same suite built with AddressSanitizer, LeakSanitizer and UndefinedBehaviorSanitizer,
    # with the full-path mutation campaign; the tests it leaves out are named in CMakePresets.json
    # (testPresets/asan) and docs/robustness.md.
    echo "== building the sanitizer tree (preset asan, build-asan/)"
    start=$(date +%s)
    cmake --preset asan > /dev/null
    cmake --build --preset asan -j "$(nproc)"
    echo "== sanitizer build took $(($(date +%s) - start)) s; running its suite"
    start=$(date +%s)
    tests/sanitizer/run_suite.sh || status=$?
    echo "== sanitizer suite took $(($(date +%s) - start)) s"
    exit "$status"
    ;;
esac
