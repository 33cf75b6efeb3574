#include "versor/scene/camera.h"

#include "versor/error.h"

namespace versor {

Spatial look_at(const vec3& eye, const vec3& target, const vec3& up) {
  const vec3 forward = target - eye;
  if (!(glm::length(forward) > 0.0f)) throw Error("look_at: the eye is at the target");
  const vec3 back = -glm::normalize(forward);
  const vec3 right_raw = glm::cross(up, back);
  if (!(glm::length(right_raw) > 1e-6f))
    throw Error("look_at: up is parallel to the view direction");
  const vec3 right = glm::normalize(right_raw);
  const vec3 true_up = glm::cross(back, right);
  // The camera's x, y, z axes in world space are the columns of its rotation.
  Spatial s;
  s.rotation = glm::normalize(glm::quat_cast(glm::mat3(right, true_up, back)));
  s.position = eye;
  return s;
}

}  // namespace versor
