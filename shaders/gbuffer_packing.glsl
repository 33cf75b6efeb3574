// A tangent frame in 32 bits for the G-buffer's orientation target: the GLSL twin of
// engine/math/quaternion_packing.{h,cpp} (see there for the layout). Checked against the C++
// code by tests/gpu/quat_parity_test.cpp.
#ifndef VERSOR_GBUFFER_PACKING_GLSL
#define VERSOR_GBUFFER_PACKING_GLSL

const float kPackRange = 0.70710678;

uint pack_component(float v, int bits) {
  float max_value = float((1u << bits) - 1u);
  // floor(x + 0.5): GLSL's round() may go either way at .5; the C++ twin does the same.
  return uint(floor(clamp((v / kPackRange) * 0.5 + 0.5, 0.0, 1.0) * max_value + 0.5));
}

float unpack_component(uint q, int bits) {
  float max_value = float((1u << bits) - 1u);
  return (float(q) / max_value * 2.0 - 1.0) * kPackRange;
}

uint pack_frame_32(vec4 q, float handedness) {
  int largest = 0;
  for (int i = 1; i < 4; ++i) {
    if (abs(q[i]) > abs(q[largest])) largest = i;
  }
  if (q[largest] < 0.0) q = -q;
  uint bits = uint(largest) << 29;
  if (handedness < 0.0) bits |= 1u << 31;
  const int widths[3] = int[3](10, 10, 9);
  const int shifts[3] = int[3](0, 10, 20);
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    if (i == largest) continue;
    bits |= pack_component(q[i], widths[k]) << shifts[k];
    ++k;
  }
  return bits;
}

// xyzw: the unit quaternion; the handedness is returned through `handedness`.
vec4 unpack_frame_32(uint bits, out float handedness) {
  int largest = int((bits >> 29) & 3u);
  const int widths[3] = int[3](10, 10, 9);
  const int shifts[3] = int[3](0, 10, 20);
  vec4 q = vec4(0.0);
  float sum = 0.0;
  int k = 0;
  for (int i = 0; i < 4; ++i) {
    if (i == largest) continue;
    q[i] = unpack_component((bits >> shifts[k]) & ((1u << widths[k]) - 1u), widths[k]);
    sum += q[i] * q[i];
    ++k;
  }
  q[largest] = sqrt(max(0.0, 1.0 - sum));
  handedness = (bits >> 31) != 0u ? -1.0 : 1.0;
  return normalize(q);
}

#endif
