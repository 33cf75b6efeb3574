// Unit dual quaternions for rigid transforms and their blending (used by skinning).
//
// real is the rotation r, dual is 0.5 * t * r with t the translation as a pure quaternion, so that
// apply(dq, p) = rotate(r, p) + t. A dual quaternion holds no scale: a spatial's uniform scale is
// applied to the point before the dual quaternion (apply_point(s, p) == apply(from_spatial(s),
// p * s.scale)), and blended scales are carried beside it.
#pragma once

#include <span>

#include "versor/math/quaternion.h"
#include "versor/math/spatial.h"

namespace versor {

struct DualQuat {
  quat real{1.0f, 0.0f, 0.0f, 0.0f};
  quat dual{0.0f, 0.0f, 0.0f, 0.0f};
};

// The rigid part (rotation, position) of s; s.scale is not represented (see above).
DualQuat dual_quat_from_spatial(const Spatial& s);

// The spatial with the rotation and translation of a unit dual quaternion and the given scale.
Spatial spatial_from_dual_quat(const DualQuat& dq, float scale = 1.0f);

// rotate(real, p) + translation. Precondition: dq is a unit dual quaternion.
vec3 apply(const DualQuat& dq, const vec3& p);

// Rotation part only, for directions and tangent frames.
vec3 apply_direction(const DualQuat& dq, const vec3& d);

// Dual-quaternion linear blending (Kavan et al.): the weighted sum, with each term negated when
// its real part lies in the opposite 4D hemisphere from the first one (the antipodality fix: q and
// -q are the same rotation but would cancel in the sum), then normalized by the real part's
// length. Preconditions: equal non-empty spans, weights >= 0 with a positive sum.
DualQuat blend(std::span<const DualQuat> transforms, std::span<const float> weights);

}  // namespace versor
