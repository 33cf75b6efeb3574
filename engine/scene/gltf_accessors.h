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

// An accessor type (SCALAR, VEC2 ... MAT4): its component count and its name for messages; an
// unknown type has 0 components.
struct AccessorType {
  int type;
  int components;
  const char* name;
};
AccessorType accessor_type(int type);

// Every reader takes sparse accessors (glTF 2.0 section 3.6.2.3) and accessors without a buffer
// view (zeros). `what` names the data in messages, e.g. "mesh 'Box' primitive 0 POSITION".

// FLOAT only (animation translations and scales).
std::vector<vec3> read_vec3(const tinygltf::Model& model, int accessor, const std::string& what);
std::vector<vec4> read_vec4(const tinygltf::Model& model, int accessor, const std::string& what);
// KHR_mesh_quantization: POSITION may also be (UNSIGNED_)BYTE or (UNSIGNED_)SHORT, normalized or
// not; morph POSITION deltas BYTE or SHORT, normalized or not; NORMAL, TANGENT and their morph
// deltas normalized BYTE or SHORT. The values are the accessor's, not yet dequantized: the
// node's transform (or a texture transform, for TEXCOORD_n) does that, as the file intends.
std::vector<vec3> read_positions(const tinygltf::Model& model, int accessor,
                                 const std::string& what);
std::vector<vec3> read_position_deltas(const tinygltf::Model& model, int accessor,
                                       const std::string& what);
std::vector<vec3> read_directions(const tinygltf::Model& model, int accessor,
                                  const std::string& what);
std::vector<vec4> read_tangents(const tinygltf::Model& model, int accessor,
                                const std::string& what);
// Animation outputs glTF lets be normalized integers: rotations (VEC4) and morph weights.
std::vector<vec4> read_rotations(const tinygltf::Model& model, int accessor,
                                 const std::string& what);
std::vector<float> read_weight_keys(const tinygltf::Model& model, int accessor,
                                    const std::string& what);
// TEXCOORD_n: FLOAT, normalized UNSIGNED_BYTE / UNSIGNED_SHORT, and with KHR_mesh_quantization
// (UNSIGNED_)BYTE / (UNSIGNED_)SHORT, normalized or not.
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
