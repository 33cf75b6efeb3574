// Directions and the sampling maths of the image-based light: the equirectangular mapping, the
// real spherical harmonics up to band 2, and GGX importance sampling. C++ twin of the mapping:
// engine/scene/environment_image.cpp.
#ifndef VERSOR_ENVIRONMENT_GLSL
#define VERSOR_ENVIRONMENT_GLSL

#include "brdf.glsl"

// u grows with the angle from -z towards +x, v from +y (0) down to -y (1).
vec2 equirect_uv(vec3 d) {
  return vec2(atan(d.x, -d.z) * (0.5 / kPi) + 0.5, acos(clamp(d.y, -1.0, 1.0)) / kPi);
}

vec3 equirect_direction(vec2 uv) {
  float phi = (uv.x - 0.5) * 2.0 * kPi, theta = uv.y * kPi;
  return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

// The 9 real SH basis functions at unit d, in the order Y00, Y1-1, Y10, Y11, Y2-2, Y2-1, Y20, Y21, Y22.
void sh_basis(vec3 d, out float y[9]) {
  y[0] = 0.282095;
  y[1] = 0.488603 * d.y;
  y[2] = 0.488603 * d.z;
  y[3] = 0.488603 * d.x;
  y[4] = 1.092548 * d.x * d.y;
  y[5] = 1.092548 * d.y * d.z;
  y[6] = 0.315392 * (3.0 * d.z * d.z - 1.0);
  y[7] = 1.092548 * d.x * d.z;
  y[8] = 0.546274 * (d.x * d.x - d.y * d.y);
}

// The i-th of n points of the Hammersley set.
vec2 hammersley(uint i, uint n) { return vec2((float(i) + 0.5) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10); }

// A half vector drawn with density D(h) (n.h) around n, for GGX of `alpha`.
vec3 ggx_half_vector(vec2 xi, vec3 n, float alpha) {
  float phi = 2.0 * kPi * xi.x;
  float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
  float sin_theta = sqrt(1.0 - cos_theta * cos_theta);
  vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
  vec3 t = normalize(cross(up, n));
  vec3 b = cross(n, t);
  return normalize(t * (sin_theta * cos(phi)) + b * (sin_theta * sin(phi)) + n * cos_theta);
}

#endif
