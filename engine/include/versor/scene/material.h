// Surface appearance for the Phong model of the forward pass.
#pragma once

#include <string>

#include "versor/math/quaternion.h"

namespace versor {

// The procedural tangent-space normal maps the built-in scenes use.
enum class NormalPattern {
  none,   // the surface's own normal
  bumps,  // a grid of raised domes, `pattern_cells` per UV unit
};

struct Material {
  std::string name;
  vec3 base_color{0.8f};  // linear RGB
  float specular = 0.5f;
  float shininess = 32.0f;       // Phong exponent
  float normal_strength = 1.0f;  // scales the normal map's tangential components
  NormalPattern pattern = NormalPattern::none;
  float pattern_cells = 8.0f;
  float checker_contrast =
      0.0f;  // 0: plain colour; up to 1: a UV checkerboard darkens alternate cells
};

}  // namespace versor
