#include "versor/geometry/vertex_encoding.h"

#include <cmath>

namespace versor {

size_t frame_bytes_per_vertex(FrameEncoding encoding) {
  return encoding == FrameEncoding::float32 ? 16 + 16 : 16 + 8;
}

glm::i16vec4 encode_snorm16(const quat& q) {
  const auto c = [](float x) {
    return static_cast<int16_t>(std::lround(glm::clamp(x, -1.0f, 1.0f) * 32767.0f));
  };
  return glm::i16vec4(c(q.x), c(q.y), c(q.z), c(q.w));
}

quat decode_snorm16(const glm::i16vec4& v) {
  return glm::normalize(quat(float(v.w), float(v.x), float(v.y), float(v.z)) * (1.0f / 32767.0f));
}

EncodingError measure_encoding_error(const std::vector<TangentFrame>& frames,
                                     FrameEncoding encoding) {
  EncodingError error;
  const auto angle = [](const vec3& a, const vec3& b) {
    return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
  };
  for (const TangentFrame& f : frames) {
    TangentFrame decoded = f;
    if (encoding == FrameEncoding::snorm16)
      decoded.rotation = decode_snorm16(encode_snorm16(f.rotation));
    error.max_normal_degrees =
        std::max(error.max_normal_degrees, angle(decoded.normal(), f.normal()));
    error.max_tangent_degrees =
        std::max(error.max_tangent_degrees, angle(decoded.tangent(), f.tangent()));
  }
  return error;
}

}  // namespace versor
