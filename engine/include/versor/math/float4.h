// Four floats in one SIMD register: the small vocabulary the spatial, tangent-frame and
// dual-quaternion hot paths are written in (spatial_kernels.h).
//
// On x86-64 this is SSE2, which every x86-64 CPU has, so the library needs no CPU dispatch and no
// build flag; elsewhere a plain four-float struct with the same operations. The two live in
// different inline namespaces (spatial_kernels.h's code too) so that a program may hold both:
// tests/math/simd_kernels_portable_test.cpp checks the portable form on this machine.
// Lane order is memory order: lane 0 is the lowest address (x of a vec3, x of a glm::quat).
#pragma once

#if defined(__SSE2__) && !defined(VERSOR_FLOAT4_PORTABLE)
#include <emmintrin.h>

#include <cstring>
#define VERSOR_FLOAT4_SSE2 1
#define VERSOR_FLOAT4_NAMESPACE sse2
#else
#define VERSOR_FLOAT4_NAMESPACE portable
#include <cmath>
#endif

namespace versor::simd {

#if VERSOR_FLOAT4_SSE2
inline namespace VERSOR_FLOAT4_NAMESPACE {

using Float4 = __m128;

inline Float4 load(const float* p) {
  return _mm_loadu_ps(p);
}
inline void store(float* p, Float4 v) {
  _mm_storeu_ps(p, v);
}
// x, y, z from memory, lane 3 zero; reads exactly three floats. The pair goes through memcpy, not
// a double* cast, because the floats need only a float's alignment.
inline Float4 load3(const float* p) {
  double xy;
  std::memcpy(&xy, p, sizeof(xy));
  return _mm_movelh_ps(_mm_castpd_ps(_mm_set_sd(xy)), _mm_load_ss(p + 2));
}
// Writes lanes 0..2 only.
inline void store3(float* p, Float4 v) {
  const double xy = _mm_cvtsd_f64(_mm_castps_pd(v));
  std::memcpy(p, &xy, sizeof(xy));
  _mm_store_ss(p + 2, _mm_movehl_ps(v, v));
}
inline Float4 set(float x, float y, float z, float w) {
  return _mm_setr_ps(x, y, z, w);
}
inline Float4 splat(float s) {
  return _mm_set1_ps(s);
}
inline Float4 add(Float4 a, Float4 b) {
  return _mm_add_ps(a, b);
}
inline Float4 sub(Float4 a, Float4 b) {
  return _mm_sub_ps(a, b);
}
inline Float4 mul(Float4 a, Float4 b) {
  return _mm_mul_ps(a, b);
}
inline Float4 div(Float4 a, Float4 b) {
  return _mm_div_ps(a, b);
}
// Result lane k is a's lane Lk.
template <int L0, int L1, int L2, int L3>
inline Float4 shuffle(Float4 a) {
  return _mm_shuffle_ps(a, a, _MM_SHUFFLE(L3, L2, L1, L0));
}
// Lanes a[L0], a[L1], b[L2], b[L3] (SSE's two-register shuffle).
template <int L0, int L1, int L2, int L3>
inline Float4 shuffle2(Float4 a, Float4 b) {
  return _mm_shuffle_ps(a, b, _MM_SHUFFLE(L3, L2, L1, L0));
}
// a[0], b[0], a[1], b[1].
inline Float4 interleave_low(Float4 a, Float4 b) {
  return _mm_unpacklo_ps(a, b);
}
template <int L>
inline Float4 splat_lane(Float4 a) {
  return shuffle<L, L, L, L>(a);
}
// Flips the sign of the lanes whose N is 1 (an exact negation: a sign-bit XOR).
template <int N0, int N1, int N2, int N3>
inline Float4 negate_lanes(Float4 a) {
  const __m128i bits = _mm_setr_epi32(N0 ? int(0x80000000u) : 0, N1 ? int(0x80000000u) : 0,
                                      N2 ? int(0x80000000u) : 0, N3 ? int(0x80000000u) : 0);
  return _mm_xor_ps(a, _mm_castsi128_ps(bits));
}
// Lanes 0..2 from xyz, lane 3 from w.
inline Float4 with_w(Float4 xyz, Float4 w) {
  const __m128 mask = _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0));
  return _mm_or_ps(_mm_and_ps(mask, xyz), _mm_andnot_ps(mask, w));
}
// 1 / sqrt(a): the 12-bit estimate refined by one Newton step (relative error about 1e-7, a few
// ulp), without the divider's latency.
inline Float4 reciprocal_sqrt(Float4 a) {
  const __m128 estimate = _mm_rsqrt_ps(a);
  const __m128 half_a_e2 =
      _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(0.5f), a), _mm_mul_ps(estimate, estimate));
  return _mm_mul_ps(estimate, _mm_sub_ps(_mm_set1_ps(1.5f), half_a_e2));
}
// Lanes 0..2 of a, lane 3 zero.
inline Float4 xyz_only(Float4 a) {
  return _mm_and_ps(a, _mm_castsi128_ps(_mm_setr_epi32(-1, -1, -1, 0)));
}
// a when the lane of `keep` is >= 0 (sign bit clear), else -a.
inline Float4 copy_sign_of(Float4 a, Float4 keep) {
  const __m128 sign = _mm_and_ps(keep, _mm_castsi128_ps(_mm_set1_epi32(int(0x80000000u))));
  return _mm_xor_ps(a, sign);
}
inline float lane0(Float4 a) {
  return _mm_cvtss_f32(a);
}

}  // namespace VERSOR_FLOAT4_NAMESPACE
#else
inline namespace VERSOR_FLOAT4_NAMESPACE {

struct Float4 {
  float f[4];
};

inline Float4 load(const float* p) {
  return {{p[0], p[1], p[2], p[3]}};
}
inline void store(float* p, Float4 v) {
  for (int i = 0; i < 4; ++i) p[i] = v.f[i];
}
inline Float4 load3(const float* p) {
  return {{p[0], p[1], p[2], 0.0f}};
}
inline void store3(float* p, Float4 v) {
  for (int i = 0; i < 3; ++i) p[i] = v.f[i];
}
inline Float4 set(float x, float y, float z, float w) {
  return {{x, y, z, w}};
}
inline Float4 splat(float s) {
  return {{s, s, s, s}};
}
#define VERSOR_FLOAT4_LANEWISE(name, expr)     \
  inline Float4 name(Float4 a, Float4 b) {     \
    Float4 r;                                  \
    for (int i = 0; i < 4; ++i) r.f[i] = expr; \
    return r;                                  \
  }
VERSOR_FLOAT4_LANEWISE(add, a.f[i] + b.f[i])
VERSOR_FLOAT4_LANEWISE(sub, a.f[i] - b.f[i])
VERSOR_FLOAT4_LANEWISE(mul, a.f[i] * b.f[i])
VERSOR_FLOAT4_LANEWISE(div, a.f[i] / b.f[i])
VERSOR_FLOAT4_LANEWISE(copy_sign_of, std::signbit(b.f[i]) ? -a.f[i] : a.f[i])
#undef VERSOR_FLOAT4_LANEWISE
template <int L0, int L1, int L2, int L3>
inline Float4 shuffle(Float4 a) {
  return {{a.f[L0], a.f[L1], a.f[L2], a.f[L3]}};
}
template <int L0, int L1, int L2, int L3>
inline Float4 shuffle2(Float4 a, Float4 b) {
  return {{a.f[L0], a.f[L1], b.f[L2], b.f[L3]}};
}
inline Float4 interleave_low(Float4 a, Float4 b) {
  return {{a.f[0], b.f[0], a.f[1], b.f[1]}};
}
template <int L>
inline Float4 splat_lane(Float4 a) {
  return splat(a.f[L]);
}
template <int N0, int N1, int N2, int N3>
inline Float4 negate_lanes(Float4 a) {
  return {
      {N0 ? -a.f[0] : a.f[0], N1 ? -a.f[1] : a.f[1], N2 ? -a.f[2] : a.f[2], N3 ? -a.f[3] : a.f[3]}};
}
inline Float4 with_w(Float4 xyz, Float4 w) {
  return {{xyz.f[0], xyz.f[1], xyz.f[2], w.f[3]}};
}
inline Float4 reciprocal_sqrt(Float4 a) {
  Float4 r;
  for (int i = 0; i < 4; ++i) r.f[i] = 1.0f / std::sqrt(a.f[i]);
  return r;
}
inline Float4 xyz_only(Float4 a) {
  return {{a.f[0], a.f[1], a.f[2], 0.0f}};
}
inline float lane0(Float4 a) {
  return a.f[0];
}

}  // namespace VERSOR_FLOAT4_NAMESPACE
#endif

inline namespace VERSOR_FLOAT4_NAMESPACE {
// Sum of all four lanes, in every lane.
inline Float4 horizontal_sum(Float4 a) {
  const Float4 pairs = add(a, shuffle<1, 0, 3, 2>(a));
  return add(pairs, shuffle<2, 3, 0, 1>(pairs));
}
}  // namespace VERSOR_FLOAT4_NAMESPACE

}  // namespace versor::simd
