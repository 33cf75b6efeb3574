// What the tests of refused input share: the message an engine call refuses with.
#pragma once

#include <string>

#include "versor/error.h"
#include "versor/scene/scene.h"

namespace versor::test {

// The message of the versor::Error that `call()` throws, or `accepted` when it throws none.
template <typename Call>
std::string error_message(const Call& call, const char* accepted = "accepted") {
  try {
    call();
  } catch (const Error& e) {
    return e.what();
  }
  return accepted;
}

// What validate(scene) refuses `scene` with, or "accepted".
inline std::string refusal(const Scene& scene) {
  return error_message([&] { validate(scene); });
}

}  // namespace versor::test
