// glTF animation sampled on the CPU into spatials (the chapter: bone transforms are interpolated on
// the CPU, weighted on the GPU). A channel animates one component (translation, rotation or scale)
// of one node's local transform; sampling sets the node's local spatial, and update_world()
// combines the hierarchy as spatials.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "versor/math/quaternion.h"

namespace versor {

struct Scene;

enum class AnimationPath { translation, rotation, scale, weights };
enum class Interpolation { step, linear, cubic_spline };

struct AnimationChannel {
  int32_t node = -1;  // index into Scene::nodes
  AnimationPath path = AnimationPath::translation;
  Interpolation interpolation = Interpolation::linear;
  std::vector<float> times;  // seconds, non-decreasing, at least one
  // One value per key (translation, scale: xyz; rotation: a unit quaternion as x, y, z, w); for
  // cubic_spline three per key: in-tangent, value, out-tangent (glTF's order).
  std::vector<vec4> values;
  // Path weights: weight_count morph weights per key (three such groups per key for cubic_spline,
  // in the same order), in `weights` instead of `values`.
  std::vector<float> weights;
  uint32_t weight_count = 0;
};

struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;
  float start = 0.0f;  // the earliest key time of any channel
  float end = 0.0f;    // the latest
  float duration() const { return end - start; }
};

// The channel's value at `time` (seconds, the file's time line), clamped to its first and last
// keys. LINEAR rotations use slerp along the shorter arc, as glTF defines; cubic-spline rotations
// are normalized. Precondition: a valid channel (see validate_animation).
vec4 sample(const AnimationChannel& channel, float time);
// A weights channel's weight_count weights at `time`, interpolated as sample() does (per weight).
std::vector<float> sample_weights(const AnimationChannel& channel, float time);

// Throws versor::Error naming `where` when the channel's node is out of range for `node_count`,
// a channel has no keys, times decrease or are not finite, the value count does not match the
// times, or a value is not finite.
void validate_animation(const Animation& animation, size_t node_count, const std::string& where);

// Poses `scene` at `time` seconds into animation `index` (0 = its first key; looped over its
// duration when `loop`, else clamped): every animated node's local spatial is rebuilt from its
// rest translation, rotation and scale with the animated components replaced, then update_world.
// A non-uniform animated scale becomes its geometric mean (a spatial holds one scale). Mirrors
// survive: a negative scale keeps its reflection (split off in x, as the importer does) and a
// node under a mirrored parent gets the reflected local spatial. Throws versor::Error, changing
// nothing, when there is no animation `index`, `time` is not finite or a channel names a node
// the scene no longer has. Between keys an interpolated scale may cross zero and change whether
// it reflects; the meshes were mirrored at load, so the axis nearest zero keeps the sign they need.
void pose_scene(Scene& scene, size_t index, float time, bool loop = true);

// Node world spatials from their locals (parents come before children in Scene::nodes), then the
// instances, lights and cameras attached to nodes. Throws versor::Error, changing nothing, when a
// parent does not come before its child or an instance, light or camera names a missing node.
void update_world(Scene& scene);

// Throws versor::Error naming the scene and the index when a parent does not come before its
// child or an instance, light or camera names a missing node (what update_world relies on).
void check_hierarchy(const Scene& scene);

}  // namespace versor
