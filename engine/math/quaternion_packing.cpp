#include "versor/math/quaternion_packing.h"

#include <cmath>

namespace versor {

namespace {

constexpr float kRange = 0.70710678f;  // 1 / sqrt(2): no kept component can be larger
constexpr int kBits[3] = {10, 10, 9};
constexpr int kShift[3] = {0, 10, 20};

uint32_t quantize(float v, int bits) {
  const float max = float((1u << bits) - 1);
  const float unit = glm::clamp((v / kRange) * 0.5f + 0.5f, 0.0f, 1.0f);
  return uint32_t(std::floor(unit * max + 0.5f));  // as the GLSL twin: floor(x + 0.5), not round()
}

float dequantize(uint32_t q, int bits) {
  const float max = float((1u << bits) - 1);
  return (float(q) / max * 2.0f - 1.0f) * kRange;
}

}  // namespace

uint32_t pack_frame_32(const TangentFrame& frame) {
  vec4 q = to_vec4(frame.rotation);
  int largest = 0;
  for (int i = 1; i < 4; ++i) {
    if (std::abs(q[i]) > std::abs(q[largest])) largest = i;
  }
  if (q[largest] < 0.0f) q = -q;
  uint32_t bits = uint32_t(largest) << 29;
  if (frame.handedness < 0.0f) bits |= 1u << 31;
  for (int i = 0, k = 0; i < 4; ++i) {
    if (i == largest) continue;
    bits |= quantize(q[i], kBits[k]) << kShift[k];
    ++k;
  }
  return bits;
}

TangentFrame unpack_frame_32(uint32_t bits) {
  const int largest = int((bits >> 29) & 3u);
  vec4 q(0.0f);
  float sum = 0.0f;
  for (int i = 0, k = 0; i < 4; ++i) {
    if (i == largest) continue;
    q[i] = dequantize((bits >> kShift[k]) & ((1u << kBits[k]) - 1u), kBits[k]);
    sum += q[i] * q[i];
    ++k;
  }
  q[largest] = std::sqrt(std::max(0.0f, 1.0f - sum));
  return TangentFrame{glm::normalize(from_vec4(q)), (bits >> 31) != 0 ? -1.0f : 1.0f};
}

}  // namespace versor
