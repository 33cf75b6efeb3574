#!/usr/bin/env bash
# Runs a test's command when the shared models it reads are there; otherwise ends the test by the
# rule of tests/support/assets.h (fails naming the missing model where the assets folder exists,
# skips with status 77 where there is none). tests/CMakeLists.txt puts it in front of every
# registered test whose command names a shared model.
#   with_models.sh ASSETS_DIR MODEL... -- COMMAND [ARG...]
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/assets.sh"
versor_assets=$1
shift
models=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  models+=("$1")
  shift
done
[ $# -gt 1 ] || { echo "usage: with_models.sh ASSETS_DIR MODEL... -- COMMAND [ARG...]" >&2; exit 2; }
shift
versor_require_models "${models[@]}"
exec "$@"
