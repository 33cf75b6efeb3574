// The inputs every mesh draw has (shared/draw.h): the view, the materials and their textures,
// the light list and the draw's constants. Included by the vertex and fragment stages of both
// tangent paths.
#ifndef VERSOR_DRAW_INPUTS_GLSL
#define VERSOR_DRAW_INPUTS_GLSL

#include "shared/draw.h"

layout(std430, set = 0, binding = VERSOR_DRAW_BINDING_VIEW) readonly buffer ViewBlock { GpuView view; };
layout(std430, set = 0, binding = VERSOR_DRAW_BINDING_MATERIALS) readonly buffer Materials {
  GpuMaterial materials[];
};
layout(std140, set = 0, binding = VERSOR_DRAW_BINDING_LIGHTS) uniform Lights { GpuLight lights[VERSOR_MAX_LIGHTS]; };
layout(set = 0, binding = VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_BASE_COLOR) uniform sampler2D base_color_texture;
layout(set = 0, binding = VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_METALLIC_ROUGHNESS) uniform sampler2D metallic_roughness_texture;
layout(set = 0, binding = VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_NORMAL) uniform sampler2D normal_texture;
layout(set = 0, binding = VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_OCCLUSION) uniform sampler2D occlusion_texture;
layout(set = 0, binding = VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_EMISSIVE) uniform sampler2D emissive_texture;
layout(set = 0, binding = VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_ANISOTROPY) uniform sampler2D anisotropy_texture;
layout(push_constant) uniform DrawBlock { GpuDrawConstants draw; };

#endif
