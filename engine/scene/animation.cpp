#include "versor/scene/animation.h"

#include <algorithm>
#include <cmath>

#include "versor/error.h"
#include "versor/scene/scene.h"

namespace versor {

namespace {

vec4 lerp(const vec4& a, const vec4& b, float u) {
  return a + (b - a) * u;
}

// glTF's spherical linear interpolation: along the shorter arc (keys normalized first: files store
// them to a few digits).
vec4 slerp_keys(const vec4& a, const vec4& b, float u) {
  return to_vec4(slerp(glm::normalize(from_vec4(a)), glm::normalize(from_vec4(b)), u));
}

}  // namespace

vec4 sample(const AnimationChannel& c, float time) {
  const size_t keys = c.times.size();
  const bool cubic = c.interpolation == Interpolation::cubic_spline;
  const auto value = [&](size_t k) { return c.values[cubic ? 3 * k + 1 : k]; };
  if (keys == 1 || time <= c.times.front()) return value(0);
  if (time >= c.times.back()) return value(keys - 1);
  // The key interval holding `time`: times[k] <= time < times[k + 1].
  const size_t k =
      size_t(std::upper_bound(c.times.begin(), c.times.end(), time) - c.times.begin()) - 1;
  const float t0 = c.times[k], t1 = c.times[k + 1], dt = t1 - t0;
  const float u = dt > 0.0f ? (time - t0) / dt : 0.0f;
  const bool rotation = c.path == AnimationPath::rotation;
  switch (c.interpolation) {
    case Interpolation::step:
      return value(k);
    case Interpolation::linear:
      return rotation ? slerp_keys(value(k), value(k + 1), u) : lerp(value(k), value(k + 1), u);
    case Interpolation::cubic_spline: {
      // Hermite spline with the out-tangent of key k and the in-tangent of key k + 1, scaled by
      // the interval (glTF 2.0, Appendix C).
      const float u2 = u * u, u3 = u2 * u;
      const vec4 out_tangent = c.values[3 * k + 2], in_tangent = c.values[3 * (k + 1)];
      const vec4 v = (2 * u3 - 3 * u2 + 1) * value(k) + dt * (u3 - 2 * u2 + u) * out_tangent +
                     (-2 * u3 + 3 * u2) * value(k + 1) + dt * (u3 - u2) * in_tangent;
      return rotation ? glm::normalize(v) : v;
    }
  }
  return value(k);
}

std::vector<float> sample_weights(const AnimationChannel& c, float time) {
  const size_t keys = c.times.size(), n = c.weight_count;
  const bool cubic = c.interpolation == Interpolation::cubic_spline;
  // Group g of key k: the values (g = 1 for cubic splines, whose groups are in, value, out).
  const auto group = [&](size_t k, size_t g) {
    return c.weights.data() + ((cubic ? 3 * k + g : k) * n);
  };
  const auto copy = [&](const float* p) { return std::vector<float>(p, p + n); };
  if (keys == 1 || time <= c.times.front()) return copy(group(0, 1));
  if (time >= c.times.back()) return copy(group(keys - 1, 1));
  const size_t k =
      size_t(std::upper_bound(c.times.begin(), c.times.end(), time) - c.times.begin()) - 1;
  const float t0 = c.times[k], t1 = c.times[k + 1], dt = t1 - t0;
  const float u = dt > 0.0f ? (time - t0) / dt : 0.0f;
  std::vector<float> out(n);
  for (size_t i = 0; i < n; ++i) {
    const float a = group(k, 1)[i], b = group(k + 1, 1)[i];
    switch (c.interpolation) {
      case Interpolation::step:
        out[i] = a;
        break;
      case Interpolation::linear:
        out[i] = a + (b - a) * u;
        break;
      case Interpolation::cubic_spline: {
        const float u2 = u * u, u3 = u2 * u;
        out[i] = (2 * u3 - 3 * u2 + 1) * a + dt * (u3 - 2 * u2 + u) * group(k, 2)[i] +
                 (-2 * u3 + 3 * u2) * b + dt * (u3 - u2) * group(k + 1, 0)[i];
        break;
      }
    }
  }
  return out;
}

void validate_animation(const Animation& a, size_t node_count, const std::string& where) {
  if (!std::isfinite(a.start) || !std::isfinite(a.end) || a.end < a.start)
    throw Error(where + ": its time range " + std::to_string(a.start) + " to " +
                std::to_string(a.end) + " is not valid");
  for (size_t i = 0; i < a.channels.size(); ++i) {
    const AnimationChannel& c = a.channels[i];
    const std::string at = where + ", channel " + std::to_string(i);
    if (c.node < 0 || size_t(c.node) >= node_count)
      throw Error(at + ": node " + std::to_string(c.node) + " does not exist");
    if (c.times.empty()) throw Error(at + ": no keys");
    for (size_t k = 0; k < c.times.size(); ++k) {
      if (!std::isfinite(c.times[k]))
        throw Error(at + ": key time " + std::to_string(k) + " is not finite");
      if (k > 0 && c.times[k] < c.times[k - 1])
        throw Error(at + ": key times decrease at key " + std::to_string(k));
    }
    const size_t per_key = c.interpolation == Interpolation::cubic_spline ? 3 : 1;
    if (c.path == AnimationPath::weights) {
      if (c.weight_count == 0 || c.weights.size() != per_key * c.times.size() * c.weight_count)
        throw Error(at + ": " + std::to_string(c.weights.size()) + " weights for " +
                    std::to_string(c.times.size()) + " keys of " + std::to_string(c.weight_count) +
                    " targets");
      for (float w : c.weights) {
        if (!std::isfinite(w)) throw Error(at + ": a weight is not finite");
      }
      continue;
    }
    if (c.values.size() != per_key * c.times.size()) {
      throw Error(at + ": " + std::to_string(c.values.size()) + " values for " +
                  std::to_string(c.times.size()) + " keys (" + std::to_string(per_key) +
                  " per key expected)");
    }
    for (const vec4& v : c.values) {
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w))
        throw Error(at + ": a value is not finite");
    }
    if (c.path == AnimationPath::rotation && c.interpolation != Interpolation::cubic_spline) {
      for (const vec4& v : c.values) {
        if (!(glm::length(v) > 1e-6f)) throw Error(at + ": a rotation key is zero");
      }
    }
  }
}

void pose_scene(Scene& scene, size_t index, float time, bool loop) {
  if (index >= scene.animations.size()) {
    throw Error("scene '" + scene.name + "' has " + std::to_string(scene.animations.size()) +
                " animation(s); there is no animation " + std::to_string(index));
  }
  if (!std::isfinite(time))
    throw Error("scene '" + scene.name + "': cannot pose at time " + std::to_string(time));
  const Animation& a = scene.animations[index];
  // Everything checked before anything changes, so that a scene edited since its validation
  // fails whole.
  validate_animation(a, scene.nodes.size(),
                     "scene '" + scene.name + "', animation '" + a.name + "'");
  check_hierarchy(scene);
  const float duration = a.duration();
  float t = time;
  if (loop && duration > 0.0f) {
    t = std::fmod(time, duration);
    if (t < 0.0f) t += duration;
  }
  t = a.start + std::clamp(t, 0.0f, duration);
  // Every animated node starts from its rest transform, with the animated components replaced.
  std::vector<uint8_t> animated(scene.nodes.size(), 0);
  std::vector<NodeTransform> poses(scene.nodes.size());
  for (const AnimationChannel& c : a.channels) {
    const size_t n = size_t(c.node);
    if (c.path == AnimationPath::weights) {
      // Checked against the node's mesh before anything changes.
      if (c.weight_count != scene.nodes[n].rest_weights.size())
        throw Error("scene '" + scene.name + "', animation '" + a.name +
                    "': " + std::to_string(c.weight_count) + " weights for node '" +
                    scene.nodes[n].name + "', whose mesh has " +
                    std::to_string(scene.nodes[n].rest_weights.size()) + " morph targets");
    }
  }
  for (Node& node : scene.nodes) node.weights = node.rest_weights;
  for (const AnimationChannel& c : a.channels) {
    const size_t n = size_t(c.node);
    if (c.path == AnimationPath::weights) {
      scene.nodes[n].weights = sample_weights(c, t);
      continue;
    }
    if (!animated[n]++) poses[n] = scene.nodes[n].rest;
    const vec4 v = sample(c, t);
    switch (c.path) {
      case AnimationPath::translation:
        poses[n].translation = vec3(v);
        break;
      case AnimationPath::rotation:
        poses[n].rotation = glm::normalize(from_vec4(v));
        break;
      case AnimationPath::scale:
        poses[n].scale = vec3(v);
        break;
      case AnimationPath::weights:
        break;
    }
  }
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    if (!animated[n]) continue;
    Node& node = scene.nodes[n];
    const bool parent_mirrored = node.parent >= 0 && scene.nodes[size_t(node.parent)].mirrored;
    // The node's meshes were mirrored at load for its world parity; between keys an interpolated
    // scale can cross zero and change it. Then the axis nearest zero takes the sign the meshes
    // need: the nearest transform that keeps the parity (the node is nearly flat along it).
    NodeTransform pose = poses[n];
    if (mirrors(pose) != (node.mirrored != parent_mirrored)) {
      const vec3 s = glm::abs(pose.scale);
      const int axis = s.x <= s.y && s.x <= s.z ? 0 : s.y <= s.z ? 1 : 2;
      pose.scale[axis] = -pose.scale[axis];  // also the sign of a zero
    }
    node.pose = poses[n];
    // Under a mirrored parent the mirror sits in the parent's meshes, so the child's local spatial
    // is the reflected one (as the importer made it); a node's own mirror stays split off in x.
    const Spatial local = spatial_from(pose).spatial;
    node.local = parent_mirrored ? reflected_x(local) : local;
  }
  update_world(scene);
}

void check_hierarchy(const Scene& scene) {
  // Runs every frame (pose_scene, update_world): messages are made only for a failure.
  const auto check = [&](int32_t node, const char* kind, const std::string& name) {
    if (node < -1 || node >= int32_t(scene.nodes.size()))
      throw Error("scene '" + scene.name + "': " + kind + " '" + name + "' names node " +
                  std::to_string(node) + ", which does not exist");
  };
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    const int32_t parent = scene.nodes[n].parent;
    if (parent >= int32_t(n))  // parents first: that is what makes one pass work
      throw Error("scene '" + scene.name + "': node " + std::to_string(n) + "'s parent " +
                  std::to_string(parent) + " does not come before it");
    if (parent < -1)
      throw Error("scene '" + scene.name + "': node " + std::to_string(n) +
                  "'s parent names node " + std::to_string(parent) + ", which does not exist");
  }
  for (const Instance& instance : scene.instances) check(instance.node, "instance", instance.name);
  for (const PointsOrLines& p : scene.points_and_lines) check(p.node, "points or lines", p.name);
  for (const PunctualLight& light : scene.lights) check(light.node, "light", light.name);
  for (const SceneCamera& camera : scene.cameras) check(camera.node, "camera", camera.name);
}

void update_world(Scene& scene) {
  check_hierarchy(scene);  // first, so that a bad index changes nothing
  for (Node& node : scene.nodes) {
    node.world =
        node.parent >= 0 ? combine(scene.nodes[size_t(node.parent)].world, node.local) : node.local;
    // Nested vanishing scales (hidden nodes) must not underflow to zero, which no spatial holds.
    node.world.scale = std::max(node.world.scale, kSmallestScale);
  }
  for (Instance& instance : scene.instances) {
    if (instance.node >= 0 && instance.skin < 0)
      instance.node_to_world = scene.nodes[size_t(instance.node)].world;
  }
  for (PointsOrLines& p : scene.points_and_lines) {
    if (p.node >= 0) p.node_to_world = scene.nodes[size_t(p.node)].world;
  }
  for (PunctualLight& light : scene.lights) {
    if (light.node < 0) continue;
    const Spatial& w = scene.nodes[size_t(light.node)].world;
    light.position = w.position;
    light.direction = w.apply_direction(vec3(0, 0, -1));
  }
  for (SceneCamera& camera : scene.cameras) {
    if (camera.node < 0) continue;
    const Spatial& w = scene.nodes[size_t(camera.node)].world;
    camera.camera.camera_to_world = Spatial{w.rotation, w.position, 1.0f};
  }
}

}  // namespace versor
