// Morph targets (glTF 2.0 section 3.7.2.2) applied on the CPU: the twin of the GPU morph pass
// (shaders/morph.comp.glsl) that the tests hold it to, and the tool for measuring what morphing
// does to the hemisphere property of the base mesh's frames.
#pragma once

#include <span>
#include <vector>

#include "versor/geometry/mesh.h"

namespace versor {

// How a morphed frame's quaternion sign is chosen. Algorithm 2.1 fixes a frame only up to sign.
enum class MorphSign {
  follow_base,  // the sign nearer the base frame's (dot >= 0), what the morph pass does
  w_positive,   // w >= 0, Algorithm 2.1 with no regard for the mesh (for comparison)
};

struct Morphed {
  std::vector<vec3> positions;       // base + sum of weight * POSITION delta
  std::vector<TangentFrame> tangent_frames;  // Algorithm 2.1 on the morphed normal and tangent
  std::vector<vec3> normals;         // the reference pipeline's: normalize(NORMAL + deltas)
  std::vector<vec4> tangents;        // TANGENT + deltas, w the base handedness
};

// The quaternion path morphs the frame's own normal and tangent (those of mesh.tangent_frames); the
// reference path the mesh's reference vectors (reference_vectors()). A morphed tangent that
// becomes parallel to its normal keeps the base tangent, orthogonalized.
// Precondition: weights.size() == mesh.targets.size().
Morphed morph(const Mesh& mesh, std::span<const float> weights,
              MorphSign sign = MorphSign::follow_base);

// How many triangles hold a pair of corner frames whose quaternions have a negative dot product
// (the pairs that interpolate the long way round; hemisphere.h).
size_t triangles_with_negative_pairs(const Mesh& mesh, std::span<const TangentFrame> frames);

}  // namespace versor
