# Sourced by the shell tests that use the shared models: the rule of tests/support/assets.h.
# Where the assets folder exists (as in CI), a missing model fails the test and names the file;
# where there is no assets folder at all, the test skips (exit status 77, which the tests
# registered with it take as a skip), saying so.
#
# versor_assets: the folder, $VERSOR_ASSETS, else ../shared/assets/gltf beside the source tree
# (a caller that was handed the folder sets versor_assets before calling the functions).
versor_assets=${VERSOR_ASSETS:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/../shared/assets/gltf}
versor_skip_status=77

# Returns when the assets folder exists; otherwise skips the test.
versor_require_assets_folder() {
  [ -d "$versor_assets" ] && return 0
  echo "no shared assets folder at $versor_assets (set VERSOR_ASSETS to use one elsewhere): skipped"
  exit "$versor_skip_status"
}

# versor_require_models FILE...: returns when every file exists; otherwise fails naming the first
# missing one, or skips where there is no assets folder.
versor_require_models() {
  local model
  for model in "$@"; do
    [ -e "$model" ] && continue
    versor_require_assets_folder
    echo "missing test model: $model (the assets folder $versor_assets is there, so the model must be too)" >&2
    exit 1
  done
}
