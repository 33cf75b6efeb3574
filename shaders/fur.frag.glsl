#version 460
#extension GL_GOOGLE_include_directive : require

// Fur, shaded by Kajiya and Kay's strand model ("Rendering fur with three dimensional textures",
// 1989): a strand is a thin cylinder, so its diffuse term is the sine between the strand's tangent
// and the light, sin(T, L), and its highlight the sine between the tangent and the half vector
// raised to an exponent. The root is darker than the tip (the coat shades its own roots); every
// shadowed light is looked up in the shadow atlas, so fur receives the scene's shadows and its own.

#include "bindings.glsl"
#include "shared/fur.h"

VERSOR_FUR_DRAW_BINDINGS(VERSOR_DECLARE_BINDING)

#include "lighting.glsl"
#include "shadows.glsl"
#include "shared/varyings.h"
#include "tone_mapping.glsl"
layout(push_constant) uniform DrawBlock { GpuFurDraw draw; };

VERSOR_FUR_VARYINGS(VERSOR_VARYING_IN)

layout(location = 0) out vec4 out_color;

vec3 kajiya_kay(vec3 base, vec3 t, vec3 l, vec3 v, float occlusion) {
  float tl = dot(t, l);
  float diffuse = sqrt(max(1.0 - tl * tl, 0.0));
  float th = dot(t, normalize(l + v));
  float highlight = pow(sqrt(max(1.0 - th * th, 0.0)), draw.tip_color.a);
  return base * diffuse * occlusion + vec3(draw.shading.x * highlight * occlusion);
}

void main() {
  vec3 t = normalize(in_tangent);
  vec3 v = normalize(toward_eye(view, in_world));
  vec3 base = mix(draw.root_color.rgb, draw.tip_color.rgb, in_u);
  float occlusion = mix(0.35, 1.0, in_u);
  vec3 light = view.ambient.rgb * base * occlusion;
  float distance = shadow_view_distance(view, in_world);
  uint lights = min(view.counts.x, uint(VERSOR_FORWARD_MAX_LIGHTS));
  uint shadowed = min(shadowed_light_end(), lights);
  for (uint i = 0u; i < lights; ++i) {
    GpuLight l = view.lights[i];
    vec3 d = normalize(to_light(l, in_world));
    // Offset towards the light: a strand's own depth is not a surface it faces.
    float lit = i < shadowed ? light_shadow(l, in_world, d, distance) : 1.0;
    light += l.color.rgb * (light_attenuation(l, in_world) * lit) * kajiya_kay(base, t, d, v, occlusion);
  }
  out_color = vec4(tone_map(light, view.exposure.x, view.tone_mapping.x), 1.0);
}
