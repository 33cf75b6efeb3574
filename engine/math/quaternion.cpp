#include "versor/math/quaternion.h"

#include <algorithm>
#include <cmath>

#include "versor/error.h"

namespace versor {

float angle_4d(const quat& a, const quat& b) {
  // acos(dot) is ill-conditioned near +-1; for unit a, b the chords |a - b| = 2 sin(theta / 2)
  // and |a + b| = 2 cos(theta / 2) keep full precision at every angle.
  const quat diff = a - b;
  const quat sum = a + b;
  return 2.0f * std::atan2(std::sqrt(glm::dot(diff, diff)), std::sqrt(glm::dot(sum, sum)));
}

float rotation_angle_between(const quat& a, const quat& b) {
  const float four_d = angle_4d(a, b);
  return 2.0f * std::min(four_d, glm::pi<float>() - four_d);
}

quat nlerp(const quat& a, const quat& b, float t) {
  const quat b_near = glm::dot(a, b) < 0.0f ? -b : b;
  return glm::normalize(a * (1.0f - t) + b_near * t);
}

quat slerp(const quat& a, const quat& b, float t) {
  const quat b_near = glm::dot(a, b) < 0.0f ? -b : b;
  const float theta = angle_4d(a, b_near);
  if (theta < 1e-4f) return nlerp(a, b_near, t);
  const float sin_theta = std::sin(theta);
  const float wa = std::sin((1.0f - t) * theta) / sin_theta;
  const float wb = std::sin(t * theta) / sin_theta;
  return a * wa + b_near * wb;
}

quat shortest_arc(const vec3& from, const vec3& to) {
  const float from_len = glm::length(from);
  const float to_len = glm::length(to);
  if (!std::isfinite(from_len) || !std::isfinite(to_len)) {
    throw Error("shortest_arc: input vector is not finite");
  }
  if (from_len == 0.0f || to_len == 0.0f) throw Error("shortest_arc: input vector has zero length");
  const vec3 f = from / from_len;
  const vec3 t = to / to_len;
  const float d = glm::dot(f, t);
  if (d < -1.0f + 1e-6f) {
    // Opposite vectors: any perpendicular axis gives a half turn; use the one least aligned with f.
    const vec3 helper = std::abs(f.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
    const vec3 axis = glm::normalize(glm::cross(f, helper));
    return quat(0.0f, axis.x, axis.y, axis.z);
  }
  // Half-way construction: q = (1 + d, f x t) normalized is the rotation by the angle between them.
  const vec3 c = glm::cross(f, t);
  return glm::normalize(quat(1.0f + d, c.x, c.y, c.z));
}

}  // namespace versor
