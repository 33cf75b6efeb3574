// A triangle mesh in the quaternion layout the chapter describes (section 2.5.2): per vertex a
// position, a tangent frame (quaternion + handedness) and a texture coordinate; no normal or
// tangent vectors.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "versor/math/tangent_frame.h"

namespace versor {

struct Mesh {
  std::string name;
  std::vector<vec3> positions;
  std::vector<TangentFrame> frames;
  std::vector<vec2> uvs;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise seen from the normal side

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return indices.size() / 3; }
};

struct Bounds {
  vec3 min{0.0f};
  vec3 max{0.0f};
};

// Throws versor::Error naming the mesh and the first problem found: attribute arrays of different
// lengths, no triangles, an index count not a multiple of 3, an index out of range, a position or
// UV that is not finite, a frame quaternion that is not unit length or a handedness not +-1.
void validate(const Mesh& mesh);

// Axis-aligned bounds of the positions. Precondition: the mesh has vertices.
Bounds bounds(const Mesh& mesh);

// Appends `part` to `mesh`, offsetting its indices.
void append(Mesh& mesh, const Mesh& part);

}  // namespace versor
