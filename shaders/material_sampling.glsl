// What a material gives a fragment, the same for every pass: the tangent-space normal (the normal
// texture or the procedural pattern) and the base colour. uv01 holds TEXCOORD_0 in xy and
// TEXCOORD_1 in zw.
#ifndef VERSOR_MATERIAL_SAMPLING_GLSL
#define VERSOR_MATERIAL_SAMPLING_GLSL

#include "normal_pattern.glsl"
#include "shared/forward.h"

vec2 material_uv(vec4 uv01, float which) { return which > 0.5 ? uv01.zw : uv01.xy; }

// glTF: texel * 2 - 1, x and y scaled by normalTexture.scale, then normalized.
vec3 material_tangent_normal(GpuMaterial material, vec4 uv01, sampler2D normal_map) {
  if ((int(material.textures.w) & VERSOR_MATERIAL_NORMAL_TEXTURE) != 0) {
    vec3 texel = texture(normal_map, material_uv(uv01, material.textures.y)).xyz * 2.0 - 1.0;
    return normalize(texel * vec3(material.textures.z, material.textures.z, 1.0));
  }
  return pattern_normal(material, uv01.xy);
}

vec3 material_base_color(GpuMaterial material, vec4 uv01, sampler2D base_color_map) {
  vec3 base = material.base_color.rgb * pattern_checker(material, uv01.xy);
  if ((int(material.textures.w) & VERSOR_MATERIAL_BASE_COLOR_TEXTURE) != 0) {
    base *= texture(base_color_map, material_uv(uv01, material.textures.x)).rgb;
  }
  return base;
}

#endif
