#include "versor/math/compact_frame.h"

#include <bit>
#include <cmath>
#include <optional>

#include "shared/compact_frame.h"

namespace versor {

namespace {

constexpr int kBits = VERSOR_COMPACT_FRAME_COMPONENT_BITS;
constexpr uint32_t kMaxCode = VERSOR_COMPACT_FRAME_MAX_CODE;
constexpr uint32_t kCodeMask = (1u << kBits) - 1u;
constexpr float kRange = std::bit_cast<float>(VERSOR_COMPACT_FRAME_RANGE_BITS);
constexpr float kStep = std::bit_cast<float>(VERSOR_COMPACT_FRAME_STEP_BITS);

// The quaternion as x y z w made positive in its largest component, that component's index, and
// whether it had to be negated.
struct Prepared {
  vec4 q;
  int largest = 0;
  bool negated = false;
};

Prepared prepare(const quat& rotation) {
  Prepared p{to_vec4(rotation)};
  for (int i = 1; i < 4; ++i)
    if (std::abs(p.q[i]) > std::abs(p.q[p.largest])) p.largest = i;
  p.negated = p.q[p.largest] < 0.0f;
  if (p.negated) p.q = -p.q;
  return p;
}

uint32_t nearest_code(float v) {
  return uint32_t(glm::clamp(std::floor((v + kRange) / kStep + 0.5f), 0.0f, float(kMaxCode)));
}

uint32_t pack(const uint32_t codes[3], int largest) {
  return codes[0] | codes[1] << kBits | codes[2] << (2 * kBits) |
         uint32_t(largest) << VERSOR_COMPACT_FRAME_INDEX_SHIFT;
}

// The frame's tangent (+x) and normal (+z) axes, the first and third columns of the rotation
// matrix of q, in double; for a q that is not quite unit they come out scaled by |q|^2, which
// the cosines below divide out.
struct Axes {
  glm::dvec3 tangent, normal;
};
Axes axes_of(const quat& q) {
  const double x = q.x, y = q.y, z = q.z, w = q.w;
  const double n = x * x + y * y + z * z + w * w;
  return {{n - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y)},
          {2.0 * (x * z + w * y), 2.0 * (y * z - w * x), n - 2.0 * (x * x + y * y)}};
}

// 1 - cos of the larger of the two axis angles between unit `target` axes and `q`'s: the
// search's cost, ordered as the larger angle itself (1 - cos rises with the angle) but with no
// trigonometry.
double larger_angle_cost(const Axes& target, const quat& q) {
  const Axes a = axes_of(q);
  const double cos_t = glm::dot(target.tangent, a.tangent) / glm::length(a.tangent);
  const double cos_n = glm::dot(target.normal, a.normal) / glm::length(a.normal);
  return 1.0 - std::min(cos_t, cos_n);
}

glm::dvec3 rotate_double(const quat& q, const glm::dvec3& v) {
  const glm::dquat d(q.w, q.x, q.y, q.z);
  return d * v;
}

}  // namespace

CompactFrame encode_compact_frame_rounded(const quat& q) {
  const Prepared p = prepare(q);
  uint32_t codes[3];
  for (int i = 0, k = 0; i < 4; ++i)
    if (i != p.largest) codes[k++] = nearest_code(p.q[i]);
  return {pack(codes, p.largest), p.negated};
}

// A code that decodes to exactly `q`, if there is one: a decoded quaternion (a compact .vsr read
// back) finds its own code, so that encoding it again changes nothing. Any component may have
// been the dropped one (where two are almost equally large, the reconstructed one can come back
// a little smaller than a kept one).
std::optional<CompactFrame> exact_code(const quat& q) {
  const vec4 v = to_vec4(q);
  for (int dropped = 0; dropped < 4; ++dropped) {
    const bool negated = v[dropped] < 0.0f;
    const vec4 p = negated ? -v : v;
    uint32_t codes[3];
    bool on_grid = true;  // the cheap test first: every kept component exactly on its code
    for (int i = 0, k = 0; i < 4; ++i) {
      if (i == dropped) continue;
      codes[k] = nearest_code(p[i]);
      on_grid = on_grid && float(codes[k]) * kStep - kRange == p[i];
      ++k;
    }
    if (!on_grid) continue;
    const CompactFrame candidate{pack(codes, dropped), negated};
    if (to_vec4(decode_compact_frame(candidate)) == v) return candidate;
  }
  return std::nullopt;
}

CompactFrame encode_compact_frame(const quat& q) {
  if (const std::optional<CompactFrame> exact = exact_code(q)) return *exact;
  const Prepared p = prepare(q);
  // The codes on either side of each kept component: 8 candidates.
  uint32_t below[3];
  for (int i = 0, k = 0; i < 4; ++i) {
    if (i == p.largest) continue;
    const float at = (p.q[i] + kRange) / kStep;
    below[k++] = uint32_t(glm::clamp(std::floor(at), 0.0f, float(kMaxCode - 1)));
  }
  CompactFrame best{pack(below, p.largest), p.negated};
  double best_error = 1e30;
  const Axes target = axes_of(q);
  // Searching one code further either way (27 candidates around the nearest, or 64 around the
  // pair) and dropping another component where two are almost equally large were measured too:
  // neither lowered the worst error.
  for (int corner = 0; corner < 8; ++corner) {
    const uint32_t codes[3] = {below[0] + (corner & 1u), below[1] + (corner >> 1 & 1u),
                               below[2] + (corner >> 2 & 1u)};
    const CompactFrame candidate{pack(codes, p.largest), p.negated};
    const double error = larger_angle_cost(target, decode_compact_frame(candidate));
    if (error < best_error) {
      best_error = error;
      best = candidate;
    }
  }
  return best;
}

quat decode_compact_frame(CompactFrame frame) {
  const int largest = int(frame.bits >> VERSOR_COMPACT_FRAME_INDEX_SHIFT);
  vec4 q(0.0f);
  float sum = 0.0f;
  for (int i = 0, k = 0; i < 4; ++i) {
    if (i == largest) continue;
    const uint32_t code = (frame.bits >> (k * kBits)) & kCodeMask;
    q[i] = float(code) * kStep - kRange;
    sum += q[i] * q[i];
    ++k;
  }
  q[largest] = std::sqrt(std::max(0.0f, 1.0f - sum));
  return from_vec4(frame.negated ? -q : q);
}

FrameAngleError frame_angle_error(const quat& a, const quat& b) {
  const auto angle = [](const glm::dvec3& u, const glm::dvec3& v) {
    return glm::degrees(std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));
  };
  const glm::dvec3 z(0, 0, 1), x(1, 0, 0);
  return {angle(rotate_double(a, z), rotate_double(b, z)),
          angle(rotate_double(a, x), rotate_double(b, x))};
}

}  // namespace versor
