// Spatial: the chapter's replacement for a homogeneous matrix (section 2.2, Table 2.1).
//
// A spatial maps a point p to rotate(rotation, p * scale) + position: scale first, then rotate,
// then translate. It cannot hold non-uniform scale, shear or mirroring; the asset pipeline reports
// those and turns mirroring into handedness and face winding.
#pragma once

#include <glm/glm.hpp>

#include "versor/math/quaternion.h"

namespace versor {

struct Spatial {
  quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // unit quaternion
  vec3 position{0.0f};
  float scale = 1.0f;  // uniform, > 0

  static Spatial identity() { return {}; }

  // rotate(rotation, p * scale) + position.
  vec3 apply_point(const vec3& p) const;
  // rotate(rotation, v * scale): a displacement, unaffected by position.
  vec3 apply_vector(const vec3& v) const;
  // rotate(rotation, d): a direction, unaffected by position and scale.
  vec3 apply_direction(const vec3& d) const;
  // Inverse of apply_point: rotate(conj(rotation), p - position) / scale.
  vec3 apply_inverse_point(const vec3& p) const;
  // Inverse of apply_direction.
  vec3 apply_inverse_direction(const vec3& d) const;
};

// The spatial that applies `inner` first and then `outer`:
// combine(outer, inner).apply_point(p) == outer.apply_point(inner.apply_point(p)).
// For a hierarchy, world = combine(parent_world, local).
Spatial combine(const Spatial& outer, const Spatial& inner);

// inverse(s).apply_point(s.apply_point(p)) == p. Precondition: s.scale > 0.
Spatial inverse(const Spatial& s);

// Interpolates position and scale linearly and rotation by slerp (shorter arc), t in [0, 1].
Spatial interpolate(const Spatial& a, const Spatial& b, float t);

// The equivalent homogeneous matrix, for tests and for the matrix reference pipeline only.
glm::mat4 to_mat4(const Spatial& s);

}  // namespace versor
