#include "versor/math/spatial.h"

#include <glm/gtc/matrix_transform.hpp>

namespace versor {

Spatial renormalized(const Spatial& s) {
  return Spatial{glm::normalize(s.rotation), s.position, s.scale};
}

void combine_each(std::span<const Spatial> outer, std::span<const Spatial> inner,
                  std::span<Spatial> out) {
  assert(outer.size() == inner.size() && inner.size() == out.size());
  // Independent combinations: throughput counts, so the rotation is applied directly (qrot).
  for (size_t i = 0; i < out.size(); ++i) {
    simd::store(out[i], simd::combine_direct(simd::load(outer[i]), simd::load(inner[i])));
  }
}

Spatial interpolate(const Spatial& a, const Spatial& b, float t) {
  Spatial result;
  result.rotation = slerp(a.rotation, b.rotation, t);
  result.position = glm::mix(a.position, b.position, t);
  result.scale = glm::mix(a.scale, b.scale, t);
  return result;
}

glm::mat4 to_mat4(const Spatial& s) {
  const glm::mat4 translation = glm::translate(glm::mat4(1.0f), s.position);
  const glm::mat4 rotation = glm::mat4_cast(s.rotation);
  const glm::mat4 scale = glm::scale(glm::mat4(1.0f), vec3(s.scale));
  return translation * rotation * scale;
}

}  // namespace versor
