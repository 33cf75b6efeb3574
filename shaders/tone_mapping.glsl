// Tone mapping where a frame's linear colour leaves the shaders for the target: scaled by the
// exposure, then mapped into [0, 1] by the view's curve (VERSOR_TONE_MAPPING_*). The same
// formulas as engine/math/tone_mapping.cpp, which the tests compare against.
#ifndef VERSOR_TONE_MAPPING_GLSL
#define VERSOR_TONE_MAPPING_GLSL

#include "shared/view.h"

// Khronos PBR Neutral.
vec3 pbr_neutral(vec3 color) {
  const float start_compression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < start_compression) return color;
  const float d = 1.0 - start_compression;
  float new_peak = 1.0 - d * d / (peak + d - start_compression);
  color *= new_peak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
  return mix(color, vec3(new_peak), g);
}

// ACES filmic, Narkowicz's fitted curve.
vec3 aces_fitted(vec3 color) {
  return clamp(color * (2.51 * color + 0.03) / (color * (2.43 * color + 0.59) + 0.14), 0.0, 1.0);
}

// `color` times `exposure` (2^EV), then the curve.
vec3 tone_map(vec3 color, float exposure, uint curve) {
  color *= exposure;
  if (curve == VERSOR_TONE_MAPPING_NEUTRAL) return pbr_neutral(color);
  if (curve == VERSOR_TONE_MAPPING_ACES) return aces_fitted(color);
  return clamp(color, 0.0, 1.0);
}

// The inverses (engine/math/tone_mapping.h): the linear colour a picture's colour in [0, 1] was
// mapped from, for KHR_materials_transmission's reads of the opaque scene's picture.
vec3 inverse_pbr_neutral(vec3 c) {
  const float start_compression = 0.8 - 0.04;
  const float desaturation = 0.15;
  const float d = 1.0 - start_compression;
  vec3 color = c;
  float new_peak = max(c.r, max(c.g, c.b));
  if (new_peak >= start_compression) {
    new_peak = min(new_peak, 1.0 - 1e-4);
    float peak = d * d / (1.0 - new_peak) - d + start_compression;
    float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
    color = (c - g * new_peak) / (1.0 - g) * (peak / new_peak);
  }
  float m = min(color.r, min(color.g, color.b));
  float x = sqrt(max(m, 0.0)) / 2.5;
  return color + (m >= 0.04 ? 0.04 : x - max(m, 0.0));
}

vec3 inverse_aces_fitted(vec3 mapped) {
  vec3 c = clamp(mapped, 0.0, 1.0);
  vec3 a = 2.43 * c - 2.51, b = 0.59 * c - 0.03, k = 0.14 * c;
  return (-b - sqrt(b * b - 4.0 * a * k)) / (2.0 * a);
}

vec3 inverse_tone_map(vec3 mapped, float exposure, uint curve) {
  vec3 color = clamp(mapped, 0.0, 1.0);
  if (curve == VERSOR_TONE_MAPPING_NEUTRAL) color = inverse_pbr_neutral(color);
  else if (curve == VERSOR_TONE_MAPPING_ACES) color = inverse_aces_fitted(color);
  return color / exposure;
}

#endif
