// Tangents from texture coordinates with MikkTSpace semantics (what glTF 2.0 prescribes when a
// mesh has a normal map but no TANGENT), and flat normals (what it prescribes without NORMAL).
//
// Tangent generation follows MikkTSpace's rules: per triangle the tangent is the direction of
// dP/du and the orientation is the sign of the triangle's UV area; per vertex corner the face
// tangent is projected into the plane of the vertex normal and weighted by the corner angle (the
// angle between the adjacent edges projected into that plane); corners are pooled per vertex
// (welded by position, normal and UV, as MikkTSpace does) and per orientation, so a vertex whose
// triangles map the texture with both orientations becomes two vertices. Vertices that share a
// pool keep their own other attributes (a second UV set, skin influences). The bitangent sign
// (TANGENT.w) follows glTF: texture coordinates have v pointing down the image and normal maps
// have +y pointing up it, so the bitangent is -dP/dv and w is -1 where the UV area is positive
// (exporters get the same by running MikkTSpace on (u, 1 - v)). What this does not reproduce of
// MikkTSpace: its splitting of a vertex's corners into groups that are not edge-connected.
#pragma once

#include <cstdint>
#include <vector>

#include "versor/math/quaternion.h"

namespace versor {

struct GeneratedTangents {
  std::vector<uint32_t> source_vertex;  // per output vertex: the input vertex it copies
  std::vector<vec4> tangents;           // per output vertex: xyz unit tangent, w = +1 or -1
  std::vector<uint32_t> indices;        // the input triangles over the output vertices
  size_t degenerate_vertices = 0;       // no usable UV gradient: tangent made from the normal
};

// Preconditions: equal sizes of positions, normals (unit) and uvs; indices a triangle list
// within range.
GeneratedTangents generate_tangents(const std::vector<vec3>& positions,
                                    const std::vector<vec3>& normals, const std::vector<vec2>& uvs,
                                    const std::vector<uint32_t>& indices);

struct FlatNormals {
  std::vector<uint32_t> source_vertex;  // per output vertex (one per triangle corner)
  std::vector<vec3> normals;
  std::vector<uint32_t> indices;    // 0, 1, 2, ... over the output vertices
  size_t degenerate_triangles = 0;  // zero area: normal +z
};

// One vertex per triangle corner with the face normal, counter-clockwise winding as glTF defines.
FlatNormals flat_normals(const std::vector<vec3>& positions, const std::vector<uint32_t>& indices);

}  // namespace versor
