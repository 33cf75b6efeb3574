// Quaternion maths for every Versor shader: the one GPU counterpart of engine/math (chapter
// section 2.7.4, quat_v.glsl). Quaternions are vec4 (x, y, z, w) with w the scalar part.
// tests/gpu/quat_parity_test.cpp checks each function here against the C++ core.
#ifndef VERSOR_QUAT_GLSL
#define VERSOR_QUAT_GLSL

#include "shared/spatial.h"

// Hamilton product a * b: rotating by (a * b) is rotating by b, then by a.
vec4 qmul(vec4 a, vec4 b) {
  return vec4(a.w * b.xyz + b.w * a.xyz + cross(a.xyz, b.xyz), a.w * b.w - dot(a.xyz, b.xyz));
}

vec4 qconj(vec4 q) { return vec4(-q.xyz, q.w); }

// Inverse of any non-zero quaternion; equals qconj for unit ones.
vec4 qinv(vec4 q) { return qconj(q) / dot(q, q); }

// Rotation of v by the unit quaternion q (chapter section 2.4.4).
vec3 qrot(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }

// Rotation by the inverse of the unit quaternion q.
vec3 qrot_inv(vec4 q, vec3 v) { return qrot(qconj(q), v); }

// Spatial forward transform (trans_for in the chapter, section 2.7.4): scale, rotate, translate.
vec3 trans_for(vec3 v, GpuSpatial s) {
  return qrot(s.rotation, v * s.position_scale.w) + s.position_scale.xyz;
}

// Spatial inverse transform (trans_inv in the chapter): undoes trans_for.
vec3 trans_inv(vec3 v, GpuSpatial s) {
  return qrot_inv(s.rotation, v - s.position_scale.xyz) / s.position_scale.w;
}

// The spatial that applies inner, then outer (as versor::combine).
GpuSpatial spatial_combine(GpuSpatial outer, GpuSpatial inner) {
  GpuSpatial result;
  result.rotation = normalize(qmul(outer.rotation, inner.rotation));
  result.position_scale = vec4(trans_for(inner.position_scale.xyz, outer),
                               outer.position_scale.w * inner.position_scale.w);
  return result;
}

// The rigid part of a spatial as a unit dual quaternion; the scale is not represented.
GpuDualQuat dq_from_spatial(GpuSpatial s) {
  GpuDualQuat dq;
  dq.real = s.rotation;
  dq.dual = 0.5 * qmul(vec4(s.position_scale.xyz, 0.0), s.rotation);
  return dq;
}

// Translation of a unit dual quaternion: the vector part of 2 * dual * conj(real).
vec3 dq_translation(GpuDualQuat dq) {
  return 2.0 * (dq.real.w * dq.dual.xyz - dq.dual.w * dq.real.xyz + cross(dq.real.xyz, dq.dual.xyz));
}

vec3 dq_apply(GpuDualQuat dq, vec3 p) { return qrot(dq.real, p) + dq_translation(dq); }

// Accumulates weight * dq into sum with the antipodality fix: a term whose real part lies in the
// other 4D hemisphere from pivot (the first real part) is negated, since q and -q are one rotation.
void dq_accumulate(inout GpuDualQuat sum, vec4 pivot, GpuDualQuat dq, float weight) {
  float w = dot(pivot, dq.real) < 0.0 ? -weight : weight;
  sum.real += w * dq.real;
  sum.dual += w * dq.dual;
}

// Normalizes an accumulated blend (dual-quaternion linear blending, Kavan et al.).
GpuDualQuat dq_normalize(GpuDualQuat sum) {
  float inv_length = 1.0 / length(sum.real);
  sum.real *= inv_length;
  sum.dual *= inv_length;
  return sum;
}

// Algorithm 2.1, step 6: an object-space vector in the tangent space (q, h), where q is the
// vertex quaternion and h its handedness (position.w): rotate, then negate x for a left-handed
// frame.
vec3 qtangent_from_object(vec4 q, float h, vec3 v) { return qrot(q, v) * vec3(h, 1.0, 1.0); }

// The inverse: a tangent-space vector (a normal-map texel) in object space.
vec3 qtangent_to_object(vec4 q, float h, vec3 t) { return qrot_inv(q, t * vec3(h, 1.0, 1.0)); }

// The frame (q, h) turned by the smallest rotation that takes its normal onto the unit
// tangent-space normal n (a normal-map texel): the surface orientation with the normal map
// applied. A half turn about the tangent comes first when n points below the surface, so that the
// shortest arc is never the singular half turn. C++ twin: versor::with_normal (tangent_frame.h).
vec4 qtangent_with_normal(vec4 q, float h, vec3 n) {
  vec3 m = n * vec3(h, 1.0, 1.0);  // in the frame's rotated, right-handed basis
  if (m.z < 0.0) {
    q = qmul(vec4(1.0, 0.0, 0.0, 0.0), q);
    m = vec3(m.x, -m.y, -m.z);
  }
  vec4 arc = normalize(vec4(-m.y, m.x, 0.0, 1.0 + m.z));  // shortest arc from +z to m
  return qmul(qconj(arc), q);
}

// The frame q (taking world vectors into frame coordinates) turned about its own +z until its +x
// is the unit world direction t, which lies in the frame's xy plane.
vec4 qframe_with_tangent(vec4 q, vec3 t) {
  vec3 local = qrot(q, t);
  float c = local.x, s = local.y;
  float length_xy = sqrt(c * c + s * s);
  if (length_xy < 1e-6) return q;
  c /= length_xy;
  s /= length_xy;
  // The turn by the angle of (c, s) about +z, from its half angle; a half turn has none.
  vec4 turn = c > -0.9999 ? normalize(vec4(0.0, 0.0, s, 1.0 + c)) : vec4(0.0, 0.0, 1.0, 0.0);
  return qmul(qconj(turn), q);
}

// Algorithm 2.1 on the GPU (CPU twin: tangent_frame_from_normal_tangent): the frame quaternion of
// a normal n and a tangent t (both any length; t is orthogonalized against n) with handedness h.
// The rows of M are (h t, n x h t, n); Q = Quaternion(M) by the largest of its four diagonal
// combinations, so that no division is by a small number. Q's sign is whichever this gives.
vec4 qframe_from_normal_tangent(vec3 n, vec3 t, float h) {
  n = normalize(n);
  vec3 r0 = h * normalize(t - n * dot(n, t));
  vec3 r1 = cross(n, r0);
  vec3 r2 = n;
  // m[i][j] = row i, column j.
  float trace = r0.x + r1.y + r2.z;
  vec4 q;
  if (trace > 0.0) {
    float s = 2.0 * sqrt(trace + 1.0);
    q = vec4(r2.y - r1.z, r0.z - r2.x, r1.x - r0.y, 0.25 * s * s) / s;
  } else if (r0.x > r1.y && r0.x > r2.z) {
    float s = 2.0 * sqrt(1.0 + r0.x - r1.y - r2.z);
    q = vec4(0.25 * s * s, r0.y + r1.x, r0.z + r2.x, r2.y - r1.z) / s;
  } else if (r1.y > r2.z) {
    float s = 2.0 * sqrt(1.0 + r1.y - r0.x - r2.z);
    q = vec4(r0.y + r1.x, 0.25 * s * s, r1.z + r2.y, r0.z - r2.x) / s;
  } else {
    float s = 2.0 * sqrt(1.0 + r2.z - r0.x - r1.y);
    q = vec4(r0.z + r2.x, r1.z + r2.y, 0.25 * s * s, r1.x - r0.y) / s;
  }
  return normalize(q);
}

// The vertex quaternion that takes world-space vectors straight into tangent space, for a node
// whose spatial rotation is node_rotation: world -> object is qconj(node_rotation), then q.
vec4 qtangent_world(vec4 q, vec4 node_rotation) { return qmul(q, qconj(node_rotation)); }

// Manual projection (Table 2.1: "manual only") of a camera-space point, camera looking down -z
// with +y up. Vulkan clip space: y points down, depth in [0, 1], reverse-Z. Perspective: an
// infinite far plane, depth = near / -z, 1 at the near plane, tending to 0 far away, which
// spreads float depth precision evenly. Orthographic: depth falls linearly from 1 at the near
// plane to 0 at the far one. projection as GpuCamera.projection.
bool orthographic(vec4 projection) { return projection.w > 0.0; }

vec4 project_view(vec3 v, vec4 projection) {
  if (orthographic(projection))
    return vec4(v.x * projection.x, -v.y * projection.y, v.z * projection.z + projection.w, 1.0);
  return vec4(v.x * projection.x, -v.y * projection.y, projection.z, -v.z);
}

// The distance along -z of a point whose depth is `depth` (the inverse of project_view's depth).
float view_distance(float depth, vec4 projection) {
  return orthographic(projection) ? (projection.w - depth) / projection.z : projection.z / depth;
}

// The camera-space point at normalized device coordinates ndc and depth `depth`.
vec3 camera_space_at(vec2 ndc, float depth, vec4 projection) {
  float distance = view_distance(depth, projection);
  float spread = orthographic(projection) ? 1.0 : distance;  // rays fan out only in perspective
  return vec3(ndc.x * spread / projection.x, -ndc.y * spread / projection.y, -distance);
}

#endif
