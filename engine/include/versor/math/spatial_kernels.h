// The arithmetic of spatials, quaternions and dual quaternions on Float4 registers: the inline
// bodies of the hot functions in spatial.h, tangent_frame.h and dual_quaternion.h.
//
// Two ways to rotate a vector, chosen per caller (docs/PERFORMANCE.md has the measurements):
//   * rotate_direct: the chapter's qrot, two cross products, 18 operations. Fewest operations, so
//     it is what batch loops use, where throughput counts.
//   * rotation_columns + apply_columns: the quaternion expanded to the three columns of its
//     rotation matrix (20 operations that depend only on the quaternion), then 3 multiplies and 3
//     adds per vector. In a chain of dependent operations the expansion runs beside the chain, so
//     the vector waits only for the multiply-adds, as long as with a matrix; and one spatial
//     applied to many points pays the expansion once.
// Quaternions are (x, y, z, w) in lanes 0..3, GLM's memory order; a spatial's position and scale
// share one register, scale in lane 3.
#pragma once

#include "versor/math/float4.h"

namespace versor::simd {
inline namespace VERSOR_FLOAT4_NAMESPACE {

// The Hamilton product a * b.
inline Float4 quat_product(Float4 a, Float4 b) {
  // Each term is one component of a times a permutation of b with signs; the signs go on a's
  // broadcast so that b (in a chain, the running value) only meets shuffles, multiplies and adds.
  const Float4 t0 = mul(splat_lane<3>(a), b);
  const Float4 t1 = mul(negate_lanes<0, 1, 0, 1>(splat_lane<0>(a)), shuffle<3, 2, 1, 0>(b));
  const Float4 t2 = mul(negate_lanes<0, 0, 1, 1>(splat_lane<1>(a)), shuffle<2, 3, 0, 1>(b));
  const Float4 t3 = mul(negate_lanes<1, 0, 0, 1>(splat_lane<2>(a)), shuffle<1, 0, 3, 2>(b));
  return add(add(t0, t1), add(t2, t3));
}

inline Float4 conjugate(Float4 q) {
  return negate_lanes<1, 1, 1, 0>(q);
}

// a x b in lanes 0..2; lane 3 is a.w * b.w - a.w * b.w = 0 for finite input.
inline Float4 cross(Float4 a, Float4 b) {
  return sub(mul(shuffle<1, 2, 0, 3>(a), shuffle<2, 0, 1, 3>(b)),
             mul(shuffle<2, 0, 1, 3>(a), shuffle<1, 2, 0, 3>(b)));
}

// rotate(q, v) = v + 2w (u x v) + u x (2 (u x v)), u = q.xyz (qrot, chapter section 2.4.4).
// Lanes 0..2; lane 3 is v's lane 3.
inline Float4 rotate_direct(Float4 q, Float4 v) {
  const Float4 u_yzx = shuffle<1, 2, 0, 3>(q), u_zxy = shuffle<2, 0, 1, 3>(q);
  Float4 t = sub(mul(u_yzx, shuffle<2, 0, 1, 3>(v)), mul(u_zxy, shuffle<1, 2, 0, 3>(v)));
  t = add(t, t);
  const Float4 u_cross_t =
      sub(mul(u_yzx, shuffle<2, 0, 1, 3>(t)), mul(u_zxy, shuffle<1, 2, 0, 3>(t)));
  return add(add(v, mul(splat_lane<3>(q), t)), u_cross_t);
}

// The columns of a 3x3 matrix, lane 3 of each free for the caller (apply_columns adds it in).
struct Columns {
  Float4 x, y, z;
};

// The columns of the rotation matrix of unit quaternion q; lane 3 of each is left as it falls
// (callers that use it set it: combine_expanded).
inline Columns rotation_columns(Float4 q) {
  // The nine entries come from three vectors of products (with q2 = 2q):
  //   D = (2xx, 2yy, 2zz), P = (2xy, 2yz, 2zx), W' = (2wz, 2wx, 2wy);
  // the off-diagonal entries are A = P + W' = (x.y, y.z, z.x) and B = P - W' = (y.x, z.y, x.z)
  // (column.row), the diagonal G = 1 - (D.yxx + D.zzy); six shuffles put them in columns.
  const Float4 q2 = add(q, q);
  const Float4 d = mul(q, q2);
  const Float4 p = mul(q, shuffle<1, 2, 0, 3>(q2));
  const Float4 w = shuffle<2, 0, 1, 3>(mul(splat_lane<3>(q), q2));
  const Float4 a = add(p, w), b = sub(p, w);
  const Float4 g =
      sub(set(1.0f, 1.0f, 1.0f, 0.0f), add(shuffle<1, 0, 0, 3>(d), shuffle<2, 2, 1, 3>(d)));
  const Float4 ga = interleave_low(g, a);                                // G.x A.x G.y A.y
  const Float4 x = shuffle2<0, 1, 2, 3>(ga, b);                          // G.x A.x B.z
  const Float4 y = shuffle2<0, 2, 1, 3>(shuffle2<0, 0, 1, 1>(b, g), a);  // B.x G.y A.y
  const Float4 z = shuffle2<0, 2, 2, 3>(shuffle2<2, 2, 1, 1>(a, b), g);  // A.z B.y G.z
  return {x, y, z};
}

inline Columns scaled(const Columns& c, Float4 s) {
  return {mul(c.x, s), mul(c.y, s), mul(c.z, s)};
}

// c.x * v.x + c.y * v.y + c.z * v.z + offset, all four lanes (lane 3: the columns' lane 3 times
// v's lanes, plus offset's lane 3).
inline Float4 apply_columns(const Columns& c, Float4 v, Float4 offset) {
  return add(add(mul(c.x, splat_lane<0>(v)), mul(c.y, splat_lane<1>(v))),
             add(mul(c.z, splat_lane<2>(v)), offset));
}

// The same for a vector in memory: each component broadcast straight from its float, so that the
// vector never waits to be assembled into a register first.
inline Float4 apply_columns(const Columns& c, const float* v, Float4 offset) {
  return add(add(mul(c.x, splat(v[0])), mul(c.y, splat(v[1]))), add(mul(c.z, splat(v[2])), offset));
}

// ---- spatials: rotation in one register, (position, scale) in another ----

struct SpatialRegisters {
  Float4 rotation;
  Float4 position_scale;
};

// The columns of the spatial's rotation times its scale: its linear part.
inline Columns scaled_rotation_columns(const SpatialRegisters& s) {
  return scaled(rotation_columns(s.rotation), splat_lane<3>(s.position_scale));
}

// combine(outer, inner) with the rotation expanded: rotation = outer.q * inner.q,
// position = outer.q applied to inner.position * outer.scale, plus outer.position,
// scale = outer.scale * inner.scale.
inline SpatialRegisters combine_expanded(const SpatialRegisters& outer,
                                         const SpatialRegisters& inner) {
  const Float4 scale = splat_lane<3>(outer.position_scale);
  Columns c = scaled_rotation_columns(outer);
  // Column x's lane 3 carries outer.scale and the offset's lane 3 is zero, so lane 3 of the
  // result is outer.scale * inner.scale: scale combined in the same multiply-adds.
  c.x = with_w(c.x, scale);
  c.y = xyz_only(c.y);
  c.z = xyz_only(c.z);
  const Float4 offset = xyz_only(outer.position_scale);
  return {quat_product(outer.rotation, inner.rotation),
          add(add(mul(c.x, shuffle<0, 0, 0, 3>(inner.position_scale)),
                  mul(c.y, splat_lane<1>(inner.position_scale))),
              add(mul(c.z, splat_lane<2>(inner.position_scale)), offset))};
}

// The same with qrot: fewer operations, longer dependency chain (for batches).
inline SpatialRegisters combine_direct(const SpatialRegisters& outer,
                                       const SpatialRegisters& inner) {
  const Float4 scale = splat_lane<3>(outer.position_scale);
  const Float4 scaled_inner = mul(inner.position_scale, scale);  // lane 3: the combined scale
  const Float4 moved = rotate_direct(outer.rotation, scaled_inner);
  return {quat_product(outer.rotation, inner.rotation),
          with_w(add(moved, outer.position_scale), scaled_inner)};
}

// ---- dual quaternions: real and dual part in one register each ----

// The translation of a unit dual quaternion, 2 * (dual * conj(real)).xyz, written out
// (2 (r.w d.xyz - d.w r.xyz + r.xyz x d.xyz)) so that it costs one cross product, not a product.
inline Float4 dual_quat_translation(Float4 real, Float4 dual) {
  const Float4 t =
      add(sub(mul(splat_lane<3>(real), dual), mul(splat_lane<3>(dual), real)), cross(real, dual));
  return xyz_only(add(t, t));
}

}  // namespace VERSOR_FLOAT4_NAMESPACE
}  // namespace versor::simd
