// Tangent space as one quaternion plus a handedness bit (chapter section 2.3, Algorithm 2.1).
//
// Given a basis T (tangent), B (bitangent), N (normal), let M be the matrix whose rows are T, B, N,
// so that M v = (T.v, B.v, N.v) takes an object-space vector into tangent space. Then
//   H = det(M) = (T x B) . N                     (equation 2.1), +1 or -1 for an orthonormal M;
//   Row(0, M) *= H                               (M is now right-handed);
//   Q = Quaternion(M)                            (so rotate(Q, v) == M v);
//   to tangent space: V' = rotate(Q, V) * (H, 1, 1).
// TangentFrame stores exactly (Q, H). On the GPU H travels in position.w (section 2.5.2) and the
// same operations are qtangent_from_object() / qtangent_to_object() in shaders/quat.glsl.
#pragma once

#include "versor/math/quaternion.h"
#include "versor/math/spatial_kernels.h"

namespace versor {

struct TangentFrame {
  quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // Q of Algorithm 2.1, unit
  float handedness = 1.0f;                // H: +1 right-handed basis, -1 left-handed

  // (T.v, B.v, N.v): an object-space vector expressed in this tangent space.
  vec3 to_tangent(const vec3& v) const;
  // c.x * T + c.y * B + c.z * N: a tangent-space vector (a normal-map texel) in object space.
  vec3 from_tangent(const vec3& c) const;

  vec3 tangent() const;
  vec3 bitangent() const;
  vec3 normal() const;
};

struct TangentBasis {
  vec3 tangent;
  vec3 bitangent;
  vec3 normal;
};

// Algorithm 2.1 on an arbitrary basis, for instance one derived from UV gradients. The normal is
// kept exact (normalized), the tangent is orthogonalized against it, and the handedness is the
// sign of (T x B) . N of the vectors as given. The bitangent is then implied:
// B = H * (N x T). Throws versor::Error naming the problem when a vector is not finite or has
// zero length, when T is parallel to N, or when B lies in the plane of T and N (no handedness).
TangentFrame tangent_frame_from_basis(const vec3& tangent, const vec3& bitangent,
                                      const vec3& normal);

// The glTF form: NORMAL, TANGENT.xyz and TANGENT.w (the handedness, B = w * (N x T)).
// Same orthogonalization and errors as tangent_frame_from_basis; w must be +1 or -1 (its sign is
// used, and w == 0 or NaN throws).
TangentFrame tangent_frame_from_normal_tangent(const vec3& normal, const vec3& tangent, float w);

// A right-handed frame whose normal is n (Frisvad 2012): continuous in n everywhere except at
// n = -z, around which the tangent turns twice, so a smooth surface gets a smooth frame field
// with no quaternion sign flip to cut. For surfaces without UVs.
// Throws versor::Error when n is not finite or has zero length.
TangentFrame tangent_frame_from_normal(const vec3& normal);

// The frame turned by the smallest rotation that takes its normal onto `tangent_normal`, a unit
// vector in the frame's tangent space (a normal-map texel): the surface orientation with the
// normal map applied, as the G-buffer stores it. The handedness is kept; when tangent_normal
// points below the surface (z < 0, as for the back face of a double-sided material) a half turn
// about the tangent comes first, so that the shortest arc is never the singular half turn.
// quat.glsl's qtangent_with_normal is the GPU twin.
TangentFrame with_normal(const TangentFrame& frame, const vec3& tangent_normal);

// The orthonormal basis (T, B, N) a frame represents; inverse of tangent_frame_from_basis on
// orthonormal input.
TangentBasis basis_from_tangent_frame(const TangentFrame& frame);

// ---- inline definitions (hot paths; see spatial.h) ----

inline vec3 TangentFrame::to_tangent(const vec3& v) const {
  // Step 6 of Algorithm 2.1: rotate, then x * H; H goes into the expanded matrix's first row.
  const simd::Float4 row_signs = simd::set(handedness, 1.0f, 1.0f, 0.0f);
  const simd::Columns c = simd::scaled(simd::rotation_columns(simd::load(&rotation.x)), row_signs);
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(c, &v.x, simd::splat(0.0f)));
  return out;
}

inline vec3 TangentFrame::from_tangent(const vec3& c) const {
  simd::Columns m = simd::rotation_columns(simd::conjugate(simd::load(&rotation.x)));
  m.x = simd::mul(m.x, simd::splat(handedness));
  vec3 out;
  simd::store3(&out.x, simd::apply_columns(m, &c.x, simd::splat(0.0f)));
  return out;
}

}  // namespace versor
