// Built-in procedural meshes with analytic tangent frames, for the default scene and tests.
//
// Each is a tessellated parametric surface: the tangent is dP/du and the bitangent dP/dv (the
// directions in which the texture coordinates grow, as for a normal map), the normal is the
// surface's own, and the frame comes from tangent_frame_from_basis (Algorithm 2.1), so that a
// surface whose UVs are mirrored gets handedness -1. Note the bitangent is +dP/dv, matching the
// procedural patterns of shaders/normal_pattern.glsl (+y along +v); glTF's is -dP/dv, because its
// v runs down the image (see tangent_generation.h).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "versor/geometry/mesh.h"

namespace versor {

struct ParametricSurface {
  std::function<vec3(vec2 st)> position;  // st in [0, 1]^2
  std::function<vec3(vec2 st)> normal;    // unit, outward
  std::function<vec2(vec2 st)> uv;
};

// A (columns + 1) x (rows + 1) vertex grid over st, two triangles per cell, wound
// counter-clockwise around the normal; triangles of zero area (at poles) are dropped.
// Preconditions: columns, rows >= 1. Throws versor::Error when the surface has no tangent frame
// somewhere (its derivatives or UV mapping are degenerate).
Mesh tessellate(const ParametricSurface& surface, uint32_t columns, uint32_t rows,
                std::string name);

// Unit sphere scaled by radius, y up. With mirrored_uv the u coordinate runs 0 -> 1 over the
// +z half and back 1 -> 0 over the -z half (a texture mirrored across the x-y plane, as artists
// do for symmetric models): the -z half is left-handed.
Mesh uv_sphere(float radius, uint32_t segments, uint32_t rings, bool mirrored_uv);

// Torus around the y axis; u runs around the ring `u_repeat` times, v around the tube.
Mesh torus(float major_radius, float minor_radius, uint32_t segments, uint32_t sides,
           float u_repeat = 6.0f, float v_repeat = 2.0f);

// A tube of `radius` along +x from 0 to `length`, open at both ends, skinned to a chain of `bones`
// joints spread evenly along it: joint b sits at x = length * (b + 0.5) / bones, and each vertex
// takes the (up to four) nearest joints with weights falling linearly to zero at two joint
// spacings, normalized. For skinning tests and benchmarks. Preconditions: rings, sides >= 1,
// bones >= 1.
Mesh skinned_tube(float length, float radius, uint32_t rings, uint32_t sides, uint32_t bones);

// Square in the x-z plane facing +y, centred on the origin, with UVs repeating `uv_repeat` times.
Mesh ground_plane(float size, float uv_repeat);

}  // namespace versor
