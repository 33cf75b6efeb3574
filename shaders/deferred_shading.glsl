// What both deferred lighting passes share: the pixel's depth and tile light list, the position
// from the depth, the material from the G-buffer, and the Phong sum (the forward passes' model)
// over the tile's lights. They differ only in how they get the surface normal.
#ifndef VERSOR_DEFERRED_SHADING_GLSL
#define VERSOR_DEFERRED_SHADING_GLSL

#extension GL_KHR_shader_subgroup_ballot : require

#include "lighting.glsl"
#include "shared/deferred.h"

layout(local_size_x = 8, local_size_y = 8) in;

layout(std140, set = 0, binding = VERSOR_DEFERRED_BINDING_LIGHTS) uniform Lights { GpuLight lights[VERSOR_MAX_LIGHTS]; };
layout(std430, set = 0, binding = VERSOR_DEFERRED_BINDING_SHADING) readonly buffer Shading { vec4 shading_slots[]; };
layout(std430, set = 0, binding = VERSOR_DEFERRED_BINDING_TILE_LIGHTS) readonly buffer TileLights { uint tile_lights[]; };
layout(std140, set = 0, binding = VERSOR_DEFERRED_BINDING_FRAME) uniform FrameBlock { GpuDeferredFrame frame; };
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_DEPTH) uniform sampler2D depth_map;
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_MATERIAL) uniform sampler2D material_map;
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_OUTPUT, rgba16f) uniform writeonly image2D lit;

// Reads this invocation's pixel depth. Returns false when there is nothing to shade: outside the
// target, or the background (then written here).
bool begin_pixel(out ivec2 pixel, out float depth) {
  pixel = ivec2(gl_GlobalInvocationID.xy);
  depth = 0.0;
  if (any(greaterThanEqual(gl_GlobalInvocationID.xy, frame.counts.yz))) return false;
  depth = texelFetch(depth_map, pixel, 0).r;
  if (depth == 0.0) {
    imageStore(lit, pixel, vec4(frame.background.rgb, 1.0));
    return false;
  }
  return true;
}

// Normalized device coordinates of the pixel's centre.
vec2 pixel_ndc(ivec2 pixel) { return (vec2(pixel) + 0.5) / vec2(frame.counts.yz) * 2.0 - 1.0; }

// The pixel's camera-space position from its depth (reverse-Z, infinite far plane): the inverse
// of project_perspective().
vec3 camera_space_from_depth(ivec2 pixel, float depth) {
  vec2 ndc = pixel_ndc(pixel);
  vec4 projection = frame.camera.projection;
  float distance = projection.z / depth;
  return vec3(ndc.x * distance / projection.x, -ndc.y * distance / projection.y, -distance);
}

// The base colour and shading slot the G-buffer pass wrote for the pixel.
vec3 gbuffer_base_color(ivec2 pixel, out uint slot) {
  vec4 texel = texelFetch(material_map, pixel, 0);
  slot = uint(texel.a * 255.0 + 0.5);
  return texel.rgb;
}

// The Phong sum over the pixel's tile's lights, in world space.
vec3 shade_with_tile_lights(ivec2 pixel, vec3 base, uint slot, vec3 n, vec3 world) {
  uint tiles_x = (frame.counts.y + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE;
  uvec2 tile = uvec2(pixel) / VERSOR_TILE_SIZE;
  uint list = (tile.y * tiles_x + tile.x) * VERSOR_TILE_LIST_STRIDE;
  vec4 shading = shading_slots[slot];
  vec3 v = normalize(frame.eye.xyz - world);
  vec3 color = base * frame.ambient.rgb;
  // A workgroup lies within one tile, so the list is the same for every invocation: saying so
  // (subgroupBroadcastFirst) lets the lights be read once per subgroup instead of per invocation.
  uint count = subgroupBroadcastFirst(tile_lights[list]);
  for (uint k = 0u; k < count; ++k) {
    GpuLight light = lights[subgroupBroadcastFirst(tile_lights[list + 1u + k])];
    // The tile's list is conservative: skip lights whose range ends before this pixel.
    vec3 d = light.position_type.xyz - world;
    float range = light.direction_range.w;
    if (range > 0.0 && dot(d, d) >= range * range) continue;
    int type = int(light.position_type.w);
    vec3 l = normalize(type == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz : light.position_type.xyz - world);
    color += phong(base, shading.x, shading.y, n, l, v, light.color.rgb * light_attenuation(light, world));
  }
  return color;
}

#endif
