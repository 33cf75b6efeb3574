#!/usr/bin/env bash
# Installs the build into a temporary prefix, builds the out-of-tree consumer against the
# installed CMake package, runs it (it renders the built-in scene headless) and checks the
# picture against the golden; also checks the pkg-config file.
#   install_test.sh BUILD_DIR SOURCE_DIR VERSOR_DIFF
set -euo pipefail
build=$1 source=$2 diff=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
cmake -S "$source/tests/install/consumer" -B "$work/consumer" -G Ninja \
      -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" > "$work/build.log"
"$work/consumer/consumer" "$work/consumer.png"
# The installed library renders what the build tree renders.
"$diff" "$source/tests/golden/default_scene.png" "$work/consumer.png"
export PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig"
version=$(pkg-config --modversion versor)
echo "pkg-config: versor $version, $(pkg-config --cflags --libs versor)"
for dir in $(pkg-config --cflags-only-I versor | sed 's/-I//g'); do
  [ -d "$dir" ] || { echo "pkg-config names a missing include directory $dir"; exit 1; }
done
grep -q "VERSOR_VERSION_STRING \"$version\"" "$work/prefix/include/versor/version.h" ||
  { echo "pkg-config version $version differs from versor/version.h"; exit 1; }
echo "installed package OK"
