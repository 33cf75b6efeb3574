// Shadow lookups for every lit pass: which of a light's views a point falls in (its cascade by
// view distance, its cube face by direction, or the spot view), the normal offset, and a PCF
// filter of hardware depth comparisons in that view's tile of the atlas (shared/shadow.h). The
// quaternion passes bring the point into the view through its spatial; the reference passes
// define VERSOR_SHADOW_MATRICES and use the view's matrix instead.
#ifndef VERSOR_SHADOWS_GLSL
#define VERSOR_SHADOWS_GLSL

#ifndef VERSOR_SHADOW_MATRICES
#include "quat.glsl"
#endif
#include "shared/shadow.h"
#include "shared/view.h"

layout(set = 0, binding = VERSOR_SHADOW_BINDING_ATLAS) uniform sampler2DShadow shadow_atlas;
layout(std140, set = 0, binding = VERSOR_SHADOW_BINDING_VIEWS) uniform ShadowBlock { GpuShadowViews shadows; };

vec4 shadow_clip(GpuShadowView s, vec3 world) {
#ifdef VERSOR_SHADOW_MATRICES
  return s.world_to_clip * vec4(world, 1.0);
#else
  return project_view(trans_inv(world, s.light_to_world), s.projection);
#endif
}

// The four atlas texels around p (in texels, from texel centres, kept within [lo, hi]) compared
// with `reference`, weighted by where p lies among them.
float bilinear_comparison(vec2 p, vec2 lo, vec2 hi, float size, float reference) {
  vec2 q = clamp(p, lo, hi);
  vec2 b = floor(q), f = q - b;
  vec4 g = textureGather(shadow_atlas, (b + 1.0) / size, reference);  // (0,1) (1,1) (1,0) (0,0)
  return mix(mix(g.w, g.z, f.x), mix(g.x, g.y, f.x), f.y);
}

// How lit `world` is in view `s` (1: fully): moved off the surface along unit normal n by
// `offset` times shadows.filtering.x texels of the view, then filtered over 3 x 3 texels (or
// 2 x 2) of depth comparisons.
float shadow_in_view(GpuShadowView s, vec3 world, vec3 n, float offset) {
  float texel = s.texel_range.x;
  if (uint(s.texel_range.w) == VERSOR_SHADOW_PERSPECTIVE) texel *= max(shadow_clip(s, world).w, 0.0);
  vec4 clip = shadow_clip(s, world + n * (texel * shadows.filtering.x * offset));
  if (!(clip.w > 0.0)) return 1.0;
  vec3 ndc = clip.xyz / clip.w;
  if (any(greaterThan(abs(ndc.xy), vec2(1.0)))) return 1.0;  // outside the view: not shadowed
  float size = float(shadows.counts.y);
  // In atlas texels, from texel centres; taps stay inside the tile (its neighbours are other
  // views).
  vec2 p = (s.atlas_rect.xy + (ndc.xy * 0.5 + 0.5) * s.atlas_rect.zw) * size - 0.5;
  vec2 lo = s.atlas_rect.xy * size + 0.5, hi = (s.atlas_rect.xy + s.atlas_rect.zw) * size - 1.5;
  float reference = ndc.z + shadows.filtering.z;
  if (shadows.filtering.y < 1.5) return bilinear_comparison(p, lo, hi, size, reference);
  // 3 x 3 texels: four bilinear comparisons half a texel either way, a tent filter over them.
  return 0.25 * (bilinear_comparison(p + vec2(-0.5, -0.5), lo, hi, size, reference) +
                 bilinear_comparison(p + vec2(0.5, -0.5), lo, hi, size, reference) +
                 bilinear_comparison(p + vec2(-0.5, 0.5), lo, hi, size, reference) +
                 bilinear_comparison(p + vec2(0.5, 0.5), lo, hi, size, reference));
}

// How lit `world` is by `light` (1: fully, or the light casts no shadow). n: the unit world normal
// the receiver is offset along; view_distance: its distance along the camera's view axis.
float light_shadow(GpuLight light, vec3 world, vec3 n, float view_distance) {
  uint count = uint(light.cone.w);
  if (light.cone.z < 0.5 || count == 0u) return 1.0;
  uint first = uint(light.cone.z + 0.5) - 1u;
  // The offset grows as the light grazes the surface, where acne would start; half of it
  // stays where the light shines straight on (the surface's own depth, compared with itself).
  vec3 l = int(light.position_type.w) == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz
                                                                  : normalize(light.position_type.xyz - world);
  float offset = 0.5 + 0.5 * clamp(1.0 - dot(n, l), 0.0, 1.0);
  uint kind = uint(shadows.views[first].texel_range.w);
  if (kind == VERSOR_SHADOW_CASCADE) {
    for (uint c = 0u; c < count; ++c) {
      GpuShadowView s = shadows.views[first + c];
      float end = s.texel_range.y;
      if (view_distance >= end) continue;
      float lit = shadow_in_view(s, world, n, offset);
      float band = s.texel_range.z;
      // Near the cascade's end the next one blends in, so that no seam shows at the border.
      if (c + 1u < count && view_distance > end - band) {
        float t = (view_distance - (end - band)) / band;
        lit = mix(lit, shadow_in_view(shadows.views[first + c + 1u], world, n, offset), t);
      }
      return lit;
    }
    return 1.0;  // beyond the last cascade
  }
  if (count == 6u) {  // a point light's cube: the face the direction from the light falls in
    vec3 d = world - light.position_type.xyz;
    vec3 a = abs(d);
    uint face = a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0u : 1u)
              : a.y >= a.z               ? (d.y >= 0.0 ? 2u : 3u)
                                         : (d.z >= 0.0 ? 4u : 5u);
    return shadow_in_view(shadows.views[first + face], world, n, offset);
  }
  return shadow_in_view(shadows.views[first], world, n, offset);
}

// The distance along the camera's view axis of a world point, for the cascade choice.
float shadow_view_distance(GpuView view, vec3 world) {
#ifdef VERSOR_SHADOW_MATRICES
  // Through the view-projection matrix: clip w is the distance for a perspective camera; an
  // orthographic one's depth is linear in it.
  vec4 c = view.view_projection * vec4(world, 1.0);
  vec4 p = view.camera.projection;
  return p.w > 0.0 ? (p.w - c.z) / p.z : c.w;  // orthographic: w > 0
#else
  return -trans_inv(world, view.camera.camera_to_world).z;
#endif
}

#endif
