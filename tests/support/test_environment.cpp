// What every test program sets before its tests run. Shadows are off unless a test asks for them
// (GpuSceneOptions::shadows.enabled): they would double the cost of every picture of the tests
// about something else. An environment that says otherwise wins (VERSOR_SHADOWS=on).
#include <cstdlib>

namespace {

const bool kShadowsOffUnlessAsked = [] {
  setenv("VERSOR_SHADOWS", "off", /*overwrite=*/0);
  return true;
}();

}  // namespace
