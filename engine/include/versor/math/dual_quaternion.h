// Unit dual quaternions for rigid transforms and their blending (used by skinning).
//
// real is the rotation r, dual is 0.5 * t * r with t the translation as a pure quaternion, so that
// apply(dq, p) = rotate(r, p) + t. A dual quaternion holds no scale: a spatial's uniform scale is
// applied to the point before the dual quaternion (apply_point(s, p) == apply(from_spatial(s),
// p * s.scale)), and blended scales are carried beside it.
#pragma once

#include <cassert>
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
inline vec3 apply(const DualQuat& dq, const vec3& p);

// Rotation part only, for directions and tangent frames.
inline vec3 apply_direction(const DualQuat& dq, const vec3& d);

// Dual-quaternion linear blending (Kavan et al.): the weighted sum, with each term negated when
// its real part lies in the opposite 4D hemisphere from the first one (the antipodality fix: q and
// -q are the same rotation but would cancel in the sum), then normalized by the real part's
// length. Preconditions: equal non-empty spans, weights >= 0 with a positive sum.
inline DualQuat blend(std::span<const DualQuat> transforms, std::span<const float> weights);

// ---- inline definitions (hot paths; see spatial.h) ----

inline vec3 apply(const DualQuat& dq, const vec3& p) {
  const simd::Float4 real = simd::load(&dq.real.x);
  const simd::Float4 moved = simd::rotate_direct(real, simd::load3(&p.x));
  vec3 out;
  simd::store3(&out.x, simd::add(moved, simd::dual_quat_translation(real, simd::load(&dq.dual.x))));
  return out;
}

inline DualQuat blend(std::span<const DualQuat> transforms, std::span<const float> weights) {
  assert(!transforms.empty() && transforms.size() == weights.size());
  using namespace simd;
  const Float4 pivot = load(&transforms[0].real.x);
  Float4 real = mul(splat(weights[0]), pivot);
  Float4 dual = mul(splat(weights[0]), load(&transforms[0].dual.x));
  for (size_t i = 1; i < transforms.size(); ++i) {
    const Float4 r = load(&transforms[i].real.x);
    // The weight takes the sign of dot(pivot, r): the antipodality fix.
    const Float4 w = copy_sign_of(splat(weights[i]), horizontal_sum(mul(pivot, r)));
    real = add(real, mul(w, r));
    dual = add(dual, mul(w, load(&transforms[i].dual.x)));
  }
  const Float4 length_squared = horizontal_sum(mul(real, real));
  assert(lane0(length_squared) > 0.0f && "blend weights must not sum to zero");
  const Float4 normalize = reciprocal_sqrt(length_squared);
  DualQuat sum;
  store(&sum.real.x, mul(real, normalize));
  store(&sum.dual.x, mul(dual, normalize));
  return sum;
}

inline vec3 apply_direction(const DualQuat& dq, const vec3& d) {
  return rotate(dq.real, d);
}

}  // namespace versor
