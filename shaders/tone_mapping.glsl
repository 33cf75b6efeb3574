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

#endif
