// Bounds-checked reading of glTF accessors (internal to the scene module). tinygltf parses the
// JSON but does not check that an accessor's elements lie inside its buffer view and buffer;
// every read here does, and throws versor::Error naming the accessor and the problem.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

#include "versor/geometry/mesh.h"

namespace versor::gltf {

// `what` names the data in messages, e.g. "mesh 'Box' primitive 0 POSITION".
std::vector<vec3> read_vec3(const tinygltf::Model& model, int accessor, const std::string& what);
std::vector<vec4> read_vec4(const tinygltf::Model& model, int accessor, const std::string& what);
// FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (as TEXCOORD_n allows).
// COLOR_0: VEC3 or VEC4 of float, normalized unsigned byte or short; vec3 gets alpha 1.
std::vector<vec4> read_color(const tinygltf::Model& model, int accessor, const std::string& what);
std::vector<vec2> read_uv(const tinygltf::Model& model, int accessor, const std::string& what);
// FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT (as WEIGHTS_n allows).
std::vector<vec4> read_weights(const tinygltf::Model& model, int accessor, const std::string& what);
// UNSIGNED_BYTE or UNSIGNED_SHORT.
std::vector<u16vec4> read_joints(const tinygltf::Model& model, int accessor,
                                 const std::string& what);
// SCALAR UNSIGNED_BYTE / UNSIGNED_SHORT / UNSIGNED_INT.
std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor,
                                   const std::string& what);
// MAT4 FLOAT (inverse bind matrices).
std::vector<glm::mat4> read_mat4(const tinygltf::Model& model, int accessor,
                                 const std::string& what);
// SCALAR FLOAT (animation times).
std::vector<float> read_scalars(const tinygltf::Model& model, int accessor,
                                const std::string& what);

}  // namespace versor::gltf
