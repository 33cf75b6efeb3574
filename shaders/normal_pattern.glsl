// Procedural tangent-space normal maps for the built-in scenes: the normal a normal-map texel
// would hold, computed from an analytic height field over UV. x follows +u (the tangent), y
// follows +v (the bitangent), z the surface normal.
#ifndef VERSOR_NORMAL_PATTERN_GLSL
#define VERSOR_NORMAL_PATTERN_GLSL

#include "shared/material.h"

// A grid of raised domes, `cells` per UV unit: height sqrt(r^2 - d^2) inside radius r of each
// cell centre. Its gradient gives the normal (-dh/du, -dh/dv, 1) before `strength` scaling.
vec3 bumps_normal(vec2 uv, float cells, float strength) {
  vec2 cell = fract(uv * cells) - 0.5;  // position within the cell, [-0.5, 0.5)
  const float radius = 0.38;
  float d2 = dot(cell, cell);
  if (d2 >= radius * radius) return vec3(0.0, 0.0, 1.0);
  // h = sqrt(r^2 - d^2) in cell units; dh/dcell = -cell / h. The dome is flattened by 0.5 so that
  // its rim slopes stay below 60 degrees.
  float h = sqrt(radius * radius - d2);
  vec2 slope = 0.5 * cell / max(h, 0.05);
  return normalize(vec3(slope * strength, 1.0));
}

vec3 pattern_normal(GpuMaterial material, vec2 uv) {
  if (int(material.pattern.x) == VERSOR_PATTERN_BUMPS) {
    return bumps_normal(uv, material.pattern.y, material.phong.z);
  }
  return vec3(0.0, 0.0, 1.0);
}

// 1 on even checker cells, 1 - contrast on odd ones (cells as for the bumps).
float pattern_checker(GpuMaterial material, vec2 uv) {
  vec2 cell = floor(uv * material.pattern.y);
  bool odd = (int(cell.x) + int(cell.y)) % 2 != 0;
  return odd ? 1.0 - material.pattern.z : 1.0;
}

#endif
