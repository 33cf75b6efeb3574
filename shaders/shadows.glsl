// Shadow lookups for every lit pass: which of a light's views a point falls in (its cascade by
// view distance, its cube face by direction, or the spot view), the normal offset, and a PCF
// filter of hardware depth comparisons in that view's tile of the atlas (shared/shadow.h). The
// quaternion passes bring the point into the view through its spatial; the reference passes
// define VERSOR_SHADOW_MATRICES and use the view's matrix instead. The includer declares the atlas
// and the views with its pass's binding list (VERSOR_SHADOW_LOOKUP_BINDINGS).
#ifndef VERSOR_SHADOWS_GLSL
#define VERSOR_SHADOWS_GLSL

#ifndef VERSOR_SHADOW_MATRICES
#include "quat.glsl"
#endif
#include "shared/shadow.h"
#include "shared/view.h"

layout(constant_id = VERSOR_SHADOW_LOOKUPS_CONSTANT) const bool kShadowLookups = true;

vec4 shadow_clip(GpuShadowView s, vec3 world) {
#ifdef VERSOR_SHADOW_MATRICES
  return s.world_to_clip * vec4(world, 1.0);
#else
  return project_view(trans_inv(world, s.light_to_world), s.projection);
#endif
}

// The weights of one axis's three texels b0, b0 + 1, b0 + 2 in a bilinear comparison at q (in
// texels, from texel centres), whose lower texel floor(q) is b0 + 0 or b0 + 1.
vec3 bilinear_weights(float q, float b0) {
  float b = floor(q), f = q - b;
  return b == b0 ? vec3(1.0 - f, f, 0.0) : vec3(0.0, 1.0 - f, f);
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
  // 3 x 3 texels: four bilinear comparisons half a texel either way (each kept within [lo, hi]),
  // a tent filter over them; 2 x 2 (one bilinear comparison) with a spread of 0. The four share
  // the 3 x 3 texels from floor of the lower one, so each texel is compared once (9 comparisons,
  // not 16) and weighted by the sum of its bilinear weights, which factor by axis. Single
  // comparisons at texel centres: lavapipe has no linear filtering of depth, and its gather of
  // depth comparisons leaks memory on every invocation.
  float spread = shadows.filtering.y > 1.5 ? 0.5 : 0.0;
  vec2 q0 = clamp(p - spread, lo, hi), q1 = clamp(p + spread, lo, hi);
  vec2 b0 = floor(q0);
  vec3 wx = bilinear_weights(q0.x, b0.x) + bilinear_weights(q1.x, b0.x);
  vec3 wy = bilinear_weights(q0.y, b0.y) + bilinear_weights(q1.y, b0.y);
  vec2 c = (b0 + 0.5) / size, d = vec2(1.0 / size);
  float lit = 0.0;
  for (int j = 0; j < 3; ++j) {
    vec3 row = vec3(texture(shadow_atlas, vec3(c + vec2(0.0, d.y * float(j)), reference)),
                    texture(shadow_atlas, vec3(c + vec2(d.x, d.y * float(j)), reference)),
                    texture(shadow_atlas, vec3(c + vec2(2.0 * d.x, d.y * float(j)), reference)));
    lit += wy[j] * dot(wx, row);
  }
  return 0.25 * lit;
}

// Lights from this index on have no shadow view. Lit passes loop over the lights before it and
// those after it in two loops, the second without lookups: a device that runs both sides of a
// branch under a mask (lavapipe) would otherwise run the lookups' code for every light.
uint shadowed_light_end() { return kShadowLookups ? shadows.counts.w : 0u; }

// How lit `world` is by `light` (1: fully, or the light casts no shadow). n: the unit world normal
// the receiver is offset along; view_distance: its distance along the camera's view axis.
float light_shadow(GpuLight light, vec3 world, vec3 n, float view_distance) {
  if (!kShadowLookups) return 1.0;  // the build for frames without shadows
  uint count = uint(light.cone.w);
  if (light.cone.z < 0.5 || count == 0u) return 1.0;
  uint first = uint(light.cone.z + 0.5) - 1u;
  // The offset grows as the light grazes the surface, where acne would start; half of it
  // stays where the light shines straight on (the surface's own depth, compared with itself).
  vec3 l = int(light.position_type.w) == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz
                                                                  : normalize(light.position_type.xyz - world);
  float offset = 0.5 + 0.5 * clamp(1.0 - dot(n, l), 0.0, 1.0);
  // Which view the receiver falls in (and, near a cascade's end, the next one, blended in so that
  // no seam shows at the border); then at most two lookups, so that the shader stays small.
  uint view = first, next = first;
  float blend = 0.0;
  if (uint(shadows.views[first].texel_range.w) == VERSOR_SHADOW_CASCADE) {
    uint c = 0u;
    while (c < count && view_distance >= shadows.views[first + c].texel_range.y) ++c;
    if (c == count) return 1.0;  // beyond the last cascade
    view = first + c;
    float end = shadows.views[view].texel_range.y, band = shadows.views[view].texel_range.z;
    if (c + 1u < count && view_distance > end - band) {
      next = view + 1u;
      blend = (view_distance - (end - band)) / band;
    }
  } else if (count == 6u) {  // a point light's cube: the face the direction from the light falls in
    vec3 d = world - light.position_type.xyz;
    vec3 a = abs(d);
    view += a.x >= a.y && a.x >= a.z ? (d.x >= 0.0 ? 0u : 1u)
          : a.y >= a.z               ? (d.y >= 0.0 ? 2u : 3u)
                                     : (d.z >= 0.0 ? 4u : 5u);
  }
  float lit = shadow_in_view(shadows.views[view], world, n, offset);
  if (blend > 0.0) lit = mix(lit, shadow_in_view(shadows.views[next], world, n, offset), blend);
  return lit;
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
