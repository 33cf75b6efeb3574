// What both deferred lighting passes share: the pixel's depth and tile light list, the position
// from the depth, the material from the G-buffer, and the sum over the tile's lights in the
// forward passes' shading model. They differ only in how they get the surface frame.
#ifndef VERSOR_DEFERRED_SHADING_GLSL
#define VERSOR_DEFERRED_SHADING_GLSL

#extension GL_KHR_shader_subgroup_ballot : require

#include "bindings.glsl"
#include "shared/deferred.h"

// The variant names its orientation target's sampler (VERSOR_DEFERRED_ORIENTATION_SAMPLER).
VERSOR_DEFERRED_BINDING_LIST(VERSOR_DECLARE_BINDING, readonly, VERSOR_DEFERRED_ORIENTATION_SAMPLER)

#include "shading.glsl"
#include "shadows.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

#include "background.glsl"
#include "gbuffer_layers.glsl"
#include "tone_mapping.glsl"
#include "light_list.glsl"

// Normalized device coordinates of the pixel's centre.
vec2 pixel_ndc(ivec2 pixel) { return (vec2(pixel) + 0.5) / vec2(view.counts.zw) * 2.0 - 1.0; }

// Reads this invocation's pixel depth. Returns false when there is nothing to shade: outside the
// target, or the background (then written here: the environment along the pixel's ray, through
// the camera spatial, in both variants, or the flat colour).
bool begin_pixel(out ivec2 pixel, out float depth) {
  pixel = ivec2(gl_GlobalInvocationID.xy);
  depth = 0.0;
  if (any(greaterThanEqual(gl_GlobalInvocationID.xy, view.counts.zw))) return false;
  depth = texelFetch(depth_map, pixel, 0).r;
  if (depth == 0.0) {
    vec3 background = background_color(camera_ray(pixel_ndc(pixel)));
    imageStore(lit, pixel, vec4(tone_map(background, view.exposure.x, view.tone_mapping.x), 1.0));
    return false;
  }
  return true;
}

// The pixel's camera-space position from its depth: the inverse of project_view().
vec3 camera_space_from_depth(ivec2 pixel, float depth) {
  return camera_space_at(pixel_ndc(pixel), depth, view.camera.projection);
}

// The material extensions' layers the G-buffer pass stored for the pixel; their clearcoat normal
// is in the pixel's stored frame, which the variant turns to world space.
GBufferLayers gbuffer_layers(ivec2 pixel) { return unpack_layers(texelFetch(layers_map, pixel, 0)); }

// What the G-buffer pass stored for the pixel; t: the tangent its variant read; nc: the unit world
// clearcoat normal.
ShadingInputs gbuffer_shading_inputs(ivec2 pixel, vec3 t, GBufferLayers layers, vec3 nc) {
  vec4 surface = texelFetch(surface_map, pixel, 0);
  vec4 phong_terms = shading_slots[uint(surface.a * 255.0 + 0.5)];
  vec4 base = texelFetch(base_color_map, pixel, 0);
  return ShadingInputs(base.rgb, surface.r, surface.g, surface.b, phong_terms.x, phong_terms.y, base.a, t,
                       layers.dielectric_f0, layers.specular_weight, nc, layers.clearcoat, layers.sheen_color,
                       layers.clearcoat_roughness, layers.sheen_roughness,
                       // transmissive surfaces are drawn after the lighting, not in the G-buffer
                       0.0, 0.0, vec3(1.0), 0.0, 1.5, 0.0, layers.iridescence, layers.iridescence_thickness,
                       phong_terms.z);
}

// Adds the ambient light and the light of the pixel's tile's lights, in world space, to the
// emissive light the G-buffer pass left in the lit target (under the clearcoat), and stores the
// sum. n: the unit world normal; t: the unit world tangent, which is the anisotropy direction
// where the material has anisotropy; layers and nc: the pixel's layers and their clearcoat normal
// in world space.
void shade_with_tile_lights(ivec2 pixel, vec3 n, vec3 t, vec3 world, GBufferLayers layers, vec3 nc) {
  if (uint(texelFetch(surface_map, pixel, 0).a * 255.0 + 0.5) == VERSOR_UNLIT_SLOT) {
    // Unlit (KHR_materials_unlit): the base colour the G-buffer pass left in the lit target.
    imageStore(lit, pixel, vec4(tone_map(imageLoad(lit, pixel).rgb, view.exposure.x, view.tone_mapping.x), 1.0));
    return;
  }
  ShadingInputs s = gbuffer_shading_inputs(pixel, t, layers, nc);
  uint model = view.shading.x;
  uint tiles_x = (view.counts.z + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE;
  uvec2 tile = uvec2(pixel) / VERSOR_TILE_SIZE;
  uint list = (tile.y * tiles_x + tile.x) * VERSOR_TILE_LIST_STRIDE;
  vec3 v = normalize(toward_eye(view, world));
  vec3 color = imageLoad(lit, pixel).rgb * coat_transmission(s, v) + shade_ambient(view, s, n, v, t);
  float view_distance = shadow_view_distance(view, world);
  // A workgroup lies within one tile, so the list is the same for every invocation: saying so
  // (subgroupBroadcastFirst) lets the lights be read once per subgroup instead of per invocation.
  uint count = subgroupBroadcastFirst(tile_lights[list]);
  // The list is in light order: the lights with shadow views first (shadowed_light_end), then
  // the others, without lookups.
  uint shadowed = shadowed_light_end(), k = 0u;
  for (; k < count; ++k) {
    uint i = subgroupBroadcastFirst(tile_lights[list + 1u + k]);
    if (i >= shadowed) break;
    color += light_share(lights[i], true, s, model, n, v, world, view_distance);
  }
  for (; k < count; ++k)
    color += light_share(lights[subgroupBroadcastFirst(tile_lights[list + 1u + k])], false, s,
                         model, n, v, world, view_distance);
  // The lit picture holds the target's colours: tone mapped here, copied to the target next.
  imageStore(lit, pixel, vec4(tone_map(color, view.exposure.x, view.tone_mapping.x), 1.0));
}

#endif
