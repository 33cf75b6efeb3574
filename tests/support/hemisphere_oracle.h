// The hemisphere rule (Algorithm 2.2) checked by the tests' own loop, not by the library's
// count_inconsistent_triangles: make_hemisphere_consistent throws when that count is not zero, so
// asserting it again afterwards could not fail, while this independent count can, should the
// library's be wrong.
#pragma once

#include <glm/glm.hpp>

#include "versor/geometry/hemisphere.h"
#include "versor/geometry/mesh.h"

namespace versor::test {

// Triangles with a pair of corners whose quaternions, as 4-vectors, have a dot product below
// -kHemisphereTolerance (pairs that close to orthogonal interpolate equally well either way).
inline size_t triangles_with_negative_corner_pairs(const Mesh& mesh) {
  size_t count = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    bool negative = false;
    for (int a = 0; a < 3; ++a) {
      const quat& p = mesh.tangent_frames[mesh.indices[t + size_t(a)]].rotation;
      const quat& q = mesh.tangent_frames[mesh.indices[t + size_t((a + 1) % 3)]].rotation;
      negative |= p.w * q.w + p.x * q.x + p.y * q.y + p.z * q.z < -kHemisphereTolerance;
    }
    count += negative;
  }
  return count;
}

}  // namespace versor::test
