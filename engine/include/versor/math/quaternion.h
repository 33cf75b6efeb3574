// Quaternion conventions and the free functions the rest of Versor builds on.
//
// Versor uses glm::quat (GLM 0.9.9). Two orders matter and they differ:
//   * the constructor takes w first:      glm::quat(w, x, y, z);
//   * the storage is x, y, z, w in memory (GLM_FORCE_QUAT_DATA_WXYZ is not defined), matching a
//     GLSL vec4 whose .w is the scalar part.
// tests/math/quaternion_test.cpp pins both. Never memcpy a glm::quat into GPU memory: use
// to_vec4()/from_vec4(), which name the components explicitly.
//
// All rotations follow the usual right-handed convention: rotate(q, v) = q * v * conj(q).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "versor/math/spatial_kernels.h"

namespace versor {

using quat = glm::quat;
using glm::vec2;
using glm::vec3;
using glm::vec4;

// (x, y, z, w) with w the scalar part, as GLSL expects.
inline vec4 to_vec4(const quat& q) {
  return vec4(q.x, q.y, q.z, q.w);
}
inline quat from_vec4(const vec4& v) {
  return quat(v.w, v.x, v.y, v.z);
}

// Rotates v by the unit quaternion q. Same formula as qrot() in shaders/quat.glsl.
inline vec3 rotate(const quat& q, const vec3& v) {
  vec3 out;
  simd::store3(&out.x, simd::rotate_direct(simd::load(&q.x), simd::load3(&v.x)));
  return out;
}

// The Hamilton product a * b (as glm's operator*, in SIMD registers).
inline quat multiply(const quat& a, const quat& b) {
  quat out;
  simd::store(&out.x, simd::quat_product(simd::load(&a.x), simd::load(&b.x)));
  return out;
}

// 4D angle between two unit quaternions as vectors, in radians, in [0, pi]. The rotation angle
// between the orientations they represent is twice the 4D angle of the shorter of q and -q.
float angle_4d(const quat& a, const quat& b);

// Angle of the rotation that takes orientation a to orientation b, in radians, in [0, pi];
// q and -q count as the same orientation.
float rotation_angle_between(const quat& a, const quat& b);

// Normalized linear interpolation. Interpolates along the shorter arc: b is negated first when
// dot(a, b) < 0. Preconditions: a and b are unit quaternions, t in [0, 1].
quat nlerp(const quat& a, const quat& b, float t);

// Spherical linear interpolation along the shorter arc (b negated when dot(a, b) < 0), constant
// angular velocity. Falls back to nlerp when the quaternions are within 1e-4 rad of each other,
// where the sin() denominator loses precision. Preconditions as for nlerp.
quat slerp(const quat& a, const quat& b, float t);

// The smallest rotation taking the unit vector from to the unit vector to. For opposite vectors
// the axis is any direction perpendicular to from (chosen deterministically).
// Throws versor::Error when either vector has zero length or is not finite.
quat shortest_arc(const vec3& from, const vec3& to);

}  // namespace versor
