#version 460
#extension GL_GOOGLE_include_directive : require

// Projects the radiance image onto the 9 real spherical harmonics (each texel weighted by its
// solid angle) and convolves them with the clamped cosine (Ramamoorthi and Hanrahan's A_l), so
// that irradiance(n) = sum of coefficient_i * Y_i(n). One workgroup; runs once per environment.

#include "bindings.glsl"
#include "environment.glsl"
#include "shared/environment.h"

layout(local_size_x = 64) in;

VERSOR_PREFILTER_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuPrefilterConstants constants; };

shared vec3 partial[64][9];

void main() {
  uint lane = gl_LocalInvocationID.x;
  int level = int(constants.size.w);
  ivec2 size = textureSize(source, level);
  vec3 sum[9];
  for (int i = 0; i < 9; ++i) sum[i] = vec3(0.0);
  for (int t = int(lane); t < size.x * size.y; t += 64) {
    ivec2 texel = ivec2(t % size.x, t / size.x);
    vec2 uv = (vec2(texel) + 0.5) / vec2(size);
    // Solid angle of an equirectangular texel: (2 pi / w) * (pi / h) * sin(theta).
    float weight = (2.0 * kPi / float(size.x)) * (kPi / float(size.y)) * sin(uv.y * kPi);
    vec3 radiance = texelFetch(source, texel, level).rgb * weight;
    float y[9];
    sh_basis(equirect_direction(uv), y);
    for (int i = 0; i < 9; ++i) sum[i] += radiance * y[i];
  }
  for (int i = 0; i < 9; ++i) partial[lane][i] = sum[i];
  barrier();
  if (lane != 0u) return;
  const float band[9] = float[9](kPi, 2.0 * kPi / 3.0, 2.0 * kPi / 3.0, 2.0 * kPi / 3.0,
                                 kPi / 4.0, kPi / 4.0, kPi / 4.0, kPi / 4.0, kPi / 4.0);
  for (int i = 0; i < 9; ++i) {
    vec3 total = vec3(0.0);
    for (int l = 0; l < 64; ++l) total += partial[l][i];
    irradiance.coefficients[i] = vec4(total * band[i], 0.0);
  }
}
