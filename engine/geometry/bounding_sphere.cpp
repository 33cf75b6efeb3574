#include "versor/geometry/bounding_sphere.h"

#include <cassert>
#include <cmath>

namespace versor {

Sphere bounding_sphere(const Mesh& mesh) {
  assert(!mesh.positions.empty());
  const Bounds box = bounds(mesh);
  const vec3 centre = 0.5f * (box.min + box.max);
  float r2 = 0.0f;
  for (const vec3& p : mesh.positions) r2 = std::max(r2, glm::dot(p - centre, p - centre));
  // A hair more than the farthest vertex, so that it stays inside after rounding.
  return {centre, std::sqrt(r2) * (1.0f + 1e-6f)};
}

}  // namespace versor
