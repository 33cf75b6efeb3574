#include "gltf_animation.h"

#include <algorithm>

#include "gltf_accessors.h"
#include "gltf_names.h"
#include "versor/error.h"

namespace versor::gltf {

namespace {

Interpolation interpolation_of(const std::string& name, const std::string& where) {
  if (name.empty() || name == "LINEAR") return Interpolation::linear;
  if (name == "STEP") return Interpolation::step;
  if (name == "CUBICSPLINE") return Interpolation::cubic_spline;
  throw Error(where + ": interpolation '" + name + "' is not STEP, LINEAR or CUBICSPLINE");
}

std::vector<vec4> read_values(const tinygltf::Model& model, int accessor, AnimationPath path,
                              const std::string& what) {
  if (path == AnimationPath::rotation) return read_rotations(model, accessor, what);
  std::vector<vec4> values;
  for (const vec3& v : read_vec3(model, accessor, what)) values.emplace_back(v, 0.0f);
  return values;
}

}  // namespace

std::vector<Animation> import_animations(const tinygltf::Model& model,
                                         const std::vector<int>& scene_node,
                                         const std::string& where_file,
                                         std::vector<std::string>& warnings) {
  std::vector<Animation> animations;
  for (size_t a = 0; a < model.animations.size(); ++a) {
    const tinygltf::Animation& in = model.animations[a];
    Animation out;
    out.name = object_name(in.name, "animation", a);
    const std::string where = where_file + ": animation '" + out.name + "'";
    bool first = true;
    for (size_t c = 0; c < in.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = in.channels[c];
      const std::string at = where + ", channel " + std::to_string(c);
      AnimationChannel channel;
      if (ch.target_path == "translation") {
        channel.path = AnimationPath::translation;
      } else if (ch.target_path == "rotation") {
        channel.path = AnimationPath::rotation;
      } else if (ch.target_path == "scale") {
        channel.path = AnimationPath::scale;
      } else if (ch.target_path == "weights") {
        channel.path = AnimationPath::weights;
      } else {
        throw Error(at + ": target path '" + ch.target_path + "' is not translation, rotation, " +
                    "scale or weights");
      }
      if (ch.target_node < 0 || size_t(ch.target_node) >= scene_node.size())
        throw Error(at + ": target node " + std::to_string(ch.target_node) + " does not exist");
      if (scene_node[size_t(ch.target_node)] < 0) {
        warnings.push_back(at + ": target node " + std::to_string(ch.target_node) +
                           " is not in the scene; channel left out");
        continue;
      }
      channel.node = scene_node[size_t(ch.target_node)];
      if (ch.sampler < 0 || size_t(ch.sampler) >= in.samplers.size())
        throw Error(at + ": sampler " + std::to_string(ch.sampler) + " does not exist");
      const tinygltf::AnimationSampler& sampler = in.samplers[size_t(ch.sampler)];
      channel.interpolation = interpolation_of(sampler.interpolation, at);
      channel.times = read_scalars(model, sampler.input, at + " key times");
      if (channel.times.empty()) throw Error(at + ": no keys");
      if (channel.path == AnimationPath::weights) {
        // As many weights per key as the node's mesh has morph targets.
        const int mesh = model.nodes[size_t(ch.target_node)].mesh;
        const size_t targets = mesh >= 0 && size_t(mesh) < model.meshes.size() &&
                                       !model.meshes[size_t(mesh)].primitives.empty()
                                   ? model.meshes[size_t(mesh)].primitives[0].targets.size()
                                   : 0;
        if (targets == 0)
          throw Error(at + ": animates the morph weights of node " +
                      std::to_string(ch.target_node) + ", whose mesh has no morph targets");
        channel.weights = read_weight_keys(model, sampler.output, at + " key values");
        channel.weight_count = uint32_t(targets);
      } else {
        channel.values = read_values(model, sampler.output, channel.path, at + " key values");
      }
      const float lo = channel.times.front(), hi = channel.times.back();
      out.start = first ? lo : std::min(out.start, lo);
      out.end = first ? hi : std::max(out.end, hi);
      first = false;
      out.channels.push_back(std::move(channel));
    }
    validate_animation(out, ~size_t(0), where);  // node indices were checked above
    animations.push_back(std::move(out));
  }
  return animations;
}

}  // namespace versor::gltf
