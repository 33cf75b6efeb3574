// Spatial: the chapter's replacement for a homogeneous matrix (section 2.2, Table 2.1).
//
// A spatial maps a point p to rotate(rotation, p * scale) + position: scale first, then rotate,
// then translate. It cannot hold non-uniform scale, shear or mirroring; the asset pipeline reports
// those and turns mirroring into handedness and face winding.
#pragma once

#include <cassert>
#include <cstddef>
#include <span>

#include <glm/glm.hpp>

#include "versor/math/quaternion.h"
#include "versor/math/spatial_kernels.h"

namespace versor {

// 16-byte aligned, rotation in the first 16 bytes and (position, scale) in the second, so that each
// half is one SIMD load.
struct alignas(16) Spatial {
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
// For a hierarchy, world = combine(parent_world, local). The rotation is the exact product: a
// product of unit quaternions is unit to within a few float roundings, as a product of rotation
// matrices is orthonormal to within them; renormalized() is for long accumulations (integrators,
// thousands of incremental steps), not for hierarchies.
Spatial combine(const Spatial& outer, const Spatial& inner);

// inverse(s).apply_point(s.apply_point(p)) == p. Precondition: s.scale > 0.
Spatial inverse(const Spatial& s);

// s with its rotation scaled back to unit length.
Spatial renormalized(const Spatial& s);

// ---- batch forms: the posing, bounds and skinning loops ----

// out[i] = s.apply_point(points[i]). Preconditions: out.size() == points.size(); out may be points.
inline void apply_points(const Spatial& s, std::span<const vec3> points, std::span<vec3> out);

// out[i] = combine(outer[i], inner[i]). Preconditions: all three the same size; out may be either
// input.
void combine_each(std::span<const Spatial> outer, std::span<const Spatial> inner,
                  std::span<Spatial> out);

// Interpolates position and scale linearly and rotation by slerp (shorter arc), t in [0, 1].
Spatial interpolate(const Spatial& a, const Spatial& b, float t);

// The equivalent homogeneous matrix, for tests and for the matrix reference pipeline only.
glm::mat4 to_mat4(const Spatial& s);

// ---- inline definitions: the single operations stay in the header so that callers' loops inline
// them (a call would put the operand through memory, which costs more than the arithmetic) ----

static_assert(sizeof(Spatial) == 32 && offsetof(Spatial, position) == 16 &&
              offsetof(Spatial, scale) == 28);

namespace simd {
inline SpatialRegisters load(const Spatial& s) {
  return {load(&s.rotation.x), load(&s.position.x)};
}
inline void store(Spatial& s, const SpatialRegisters& r) {
  store(&s.rotation.x, r.rotation);
  store(&s.position.x, r.position_scale);
}
}  // namespace simd

inline vec3 Spatial::apply_point(const vec3& p) const {
  const simd::SpatialRegisters s = simd::load(*this);
  const simd::Columns c = simd::scaled_rotation_columns(s);
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(c, &p.x, s.position_scale));
  return out;
}

inline vec3 Spatial::apply_vector(const vec3& v) const {
  const simd::SpatialRegisters s = simd::load(*this);
  const simd::Columns c = simd::scaled_rotation_columns(s);
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(c, &v.x, simd::splat(0.0f)));
  return out;
}

inline vec3 Spatial::apply_direction(const vec3& d) const {
  const simd::Columns c = simd::rotation_columns(simd::load(&rotation.x));
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(c, &d.x, simd::splat(0.0f)));
  return out;
}

inline vec3 Spatial::apply_inverse_point(const vec3& p) const {
  const simd::SpatialRegisters s = simd::load(*this);
  const simd::Columns c =
      simd::scaled(simd::rotation_columns(simd::conjugate(s.rotation)),
                   simd::div(simd::splat(1.0f), simd::splat_lane<3>(s.position_scale)));
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(c, simd::sub(simd::load3(&p.x), s.position_scale),
                                           simd::splat(0.0f)));
  return out;
}

inline vec3 Spatial::apply_inverse_direction(const vec3& d) const {
  const simd::Columns c = simd::rotation_columns(simd::conjugate(simd::load(&rotation.x)));
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(c, &d.x, simd::splat(0.0f)));
  return out;
}

inline Spatial combine(const Spatial& outer, const Spatial& inner) {
  Spatial result;
  simd::store(result, simd::combine_expanded(simd::load(outer), simd::load(inner)));
  return result;
}

inline Spatial inverse(const Spatial& s) {
  assert(s.scale > 0.0f && "a spatial with non-positive scale has no inverse");
  // rotation' = conj(q), scale' = 1 / scale, position' = -rotate(conj(q), position) * scale'.
  const simd::SpatialRegisters r = simd::load(s);
  const simd::Float4 reciprocal =
      simd::div(simd::splat(1.0f), simd::splat_lane<3>(r.position_scale));
  const simd::Float4 rotation = simd::conjugate(r.rotation);
  const simd::Columns c =
      simd::scaled(simd::rotation_columns(rotation), simd::negate_lanes<1, 1, 1, 1>(reciprocal));
  Spatial result;
  simd::store(result,
              {rotation, simd::with_w(simd::apply_columns(c, r.position_scale, simd::splat(0.0f)),
                                      reciprocal)});
  return result;
}

inline void apply_points(const Spatial& s, std::span<const vec3> points, std::span<vec3> out) {
  assert(points.size() == out.size());
  // One expansion for all the points, into the columns of the equivalent affine matrix; the loop
  // is then the form the compiler vectorizes across points (four points in three registers).
  const glm::mat3 r = glm::mat3_cast(s.rotation) * s.scale;
  const glm::mat4 m(vec4(r[0], 0.0f), vec4(r[1], 0.0f), vec4(r[2], 0.0f), vec4(s.position, 1.0f));
  const vec3* in = points.data();
  vec3* to = out.data();
  for (size_t i = 0; i < points.size(); ++i) to[i] = vec3(m * vec4(in[i], 1.0f));
}

}  // namespace versor
