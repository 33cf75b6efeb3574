#include "versor/math/tangent_frame.h"

#include <cmath>
#include <string>

#include "versor/error.h"

namespace versor {

namespace {

bool finite(const vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

vec3 checked_unit(const vec3& v, const char* what) {
  if (!finite(v)) throw Error(std::string("tangent frame: ") + what + " is not finite");
  const float length = glm::length(v);
  if (!(length > 0.0f)) throw Error(std::string("tangent frame: ") + what + " has zero length");
  return v / length;
}

// Steps 3 to 5 of Algorithm 2.1 for an orthonormal (t, n) and a known handedness.
TangentFrame frame_from_rows(const vec3& t, const vec3& n, float h) {
  const vec3 row0 = h * t;                // step 3: Row(0, M) *= H
  const vec3 row1 = glm::cross(n, row0);  // right-handed: row0 x row1 == row2
  // glm::mat3 takes columns; the matrix with rows (row0, row1, n) is the transpose of these
  // columns.
  const glm::mat3 m = glm::transpose(glm::mat3(row0, row1, n));
  return TangentFrame{glm::normalize(glm::quat_cast(m)), h};  // step 4: Q = Quaternion(M)
}

vec3 orthogonal_tangent(const vec3& tangent, const vec3& n) {
  const vec3 t = checked_unit(tangent, "tangent");
  const vec3 t_perp = t - n * glm::dot(n, t);
  const float length = glm::length(t_perp);
  if (length < 1e-6f) throw Error("tangent frame: tangent is parallel to the normal");
  return t_perp / length;
}

}  // namespace

vec3 TangentFrame::tangent() const {
  return from_tangent(vec3(1, 0, 0));
}
vec3 TangentFrame::bitangent() const {
  return from_tangent(vec3(0, 1, 0));
}
vec3 TangentFrame::normal() const {
  return from_tangent(vec3(0, 0, 1));
}

TangentFrame tangent_frame_from_basis(const vec3& tangent, const vec3& bitangent,
                                      const vec3& normal) {
  const vec3 n = checked_unit(normal, "normal");
  const vec3 t = orthogonal_tangent(tangent, n);
  const vec3 b = checked_unit(bitangent, "bitangent");
  // Equation 2.1 on the vectors as given (unit length, so the threshold is an angle measure).
  const float det = glm::dot(glm::cross(checked_unit(tangent, "tangent"), b), n);
  if (std::abs(det) < 1e-6f) {
    throw Error("tangent frame: bitangent lies in the tangent-normal plane, handedness undefined");
  }
  return frame_from_rows(t, n, det > 0.0f ? 1.0f : -1.0f);
}

TangentFrame tangent_frame_from_normal_tangent(const vec3& normal, const vec3& tangent, float w) {
  if (!std::isfinite(w) || w == 0.0f) {
    throw Error("tangent frame: handedness w must be +1 or -1, got " + std::to_string(w));
  }
  const vec3 n = checked_unit(normal, "normal");
  return frame_from_rows(orthogonal_tangent(tangent, n), n, w > 0.0f ? 1.0f : -1.0f);
}

TangentFrame tangent_frame_from_normal(const vec3& normal) {
  const vec3 n = checked_unit(normal, "normal");
  // Frisvad's construction (2012), in double precision: continuous everywhere except at n = -z,
  // where the tangent turns twice around the normal. A double turn is a full turn of the
  // quaternion, so the field has no sign flip around it and the hemisphere preprocessing can
  // give a smooth surface consistent signs without a cut. (Duff et al.'s branchless variant would
  // add a jump along the whole z = 0 great circle.)
  if (n.z < -0.9999999f) return frame_from_rows(vec3(0, -1, 0), n, 1.0f);
  const double a = 1.0 / (1.0 + double(n.z));
  const double b = -double(n.x) * double(n.y) * a;
  const glm::dvec3 t(1.0 - double(n.x) * double(n.x) * a, b, -double(n.x));
  return frame_from_rows(glm::normalize(vec3(t)), n, 1.0f);
}

TangentBasis basis_from_tangent_frame(const TangentFrame& frame) {
  return TangentBasis{frame.tangent(), frame.bitangent(), frame.normal()};
}

TangentFrame with_normal(const TangentFrame& frame, const vec3& tangent_normal) {
  // The normal in the frame's rotated (right-handed) basis: from_tangent() negates x first for a
  // left-handed frame.
  vec3 m = tangent_normal * vec3(frame.handedness, 1.0f, 1.0f);
  quat q = frame.rotation;
  if (m.z < 0.0f) {
    q = quat(0.0f, 1.0f, 0.0f, 0.0f) * q;  // half turn about the tangent (x)
    m = vec3(m.x, -m.y, -m.z);
  }
  // Shortest arc s from +z to m; the turned frame is conj(s) * q.
  const quat arc = glm::normalize(quat(1.0f + m.z, -m.y, m.x, 0.0f));
  return TangentFrame{glm::conjugate(arc) * q, frame.handedness};
}

}  // namespace versor
