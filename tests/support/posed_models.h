// The shared models that move and the poses the tests check them in: which models a test over
// "every skinned (or animated) shared model" reads, how it imports them (images left encoded:
// posing looks at no texture), and each animation of a model at a list of times.
//
// Both walks stop at the first fatal failure (an ASSERT_* inside `check`), as the loops they
// replace did: an ASSERT in the callback ends the callback only, so the walk checks
// HasFatalFailure() after each call.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <vector>

#include "assets.h"
#include "versor/scene/animation.h"
#include "versor/scene/gltf_import.h"

namespace versor::test {

inline bool has_skins(const Scene& scene) {
  return !scene.skins.empty();
}
inline bool has_animations(const Scene& scene) {
  return !scene.animations.empty();
}

// Imports each of `models` with its images left encoded and calls check(file, scene) on those
// `keep(scene)` accepts. Returns how many were checked (the tests hold it to a minimum, so that a
// list of models that lost its skins does not pass by checking nothing).
template <class Keep, class Check>
size_t for_each_imported(const std::vector<std::filesystem::path>& models, Keep keep, Check check) {
  size_t checked = 0;
  for (const std::filesystem::path& file : models) {
    Scene scene = import_gltf(file, images_left_encoded());
    if (!keep(scene)) continue;
    ++checked;
    check(file, scene);
    if (::testing::Test::HasFatalFailure()) break;
  }
  return checked;
}

// Poses `scene` (pose_scene, looping) in each of its animations at each of `times`, and after
// each pose calls check(animation, time).
template <class Check>
void for_each_pose(Scene& scene, std::initializer_list<float> times, Check check) {
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    for (const float t : times) {
      pose_scene(scene, a, t);
      check(a, t);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

}  // namespace versor::test
