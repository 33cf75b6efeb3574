// Tiled light culling and shading for both deferred lighting passes. One workgroup per
// VERSOR_TILE_SIZE square tile: the tile's depth range and its four side planes bound a box in
// camera space; every light whose sphere of influence (glTF range) reaches that box goes into the
// tile's list in shared memory, and each pixel then loops over its tile's list only. Lights without
// a range, and directional lights, reach every tile. Culling works in camera space from the
// projection's four numbers, so both variants share it; they differ in how they get the surface.
#ifndef VERSOR_DEFERRED_TILES_GLSL
#define VERSOR_DEFERRED_TILES_GLSL

#include "lighting.glsl"
#include "shared/deferred.h"

layout(local_size_x = VERSOR_TILE_SIZE, local_size_y = VERSOR_TILE_SIZE) in;

layout(std430, set = 0, binding = VERSOR_DEFERRED_BINDING_LIGHTS) readonly buffer Lights { GpuLight lights[]; };
layout(std430, set = 0, binding = VERSOR_DEFERRED_BINDING_LIGHT_SPHERES) readonly buffer LightSpheres { vec4 light_spheres[]; };
layout(std430, set = 0, binding = VERSOR_DEFERRED_BINDING_SHADING) readonly buffer Shading { vec4 shading_slots[]; };
layout(std140, set = 0, binding = VERSOR_DEFERRED_BINDING_FRAME) uniform FrameBlock { GpuDeferredFrame frame; };
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_DEPTH) uniform sampler2D depth_map;
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_MATERIAL) uniform sampler2D material_map;
layout(set = 0, binding = VERSOR_DEFERRED_BINDING_OUTPUT, rgba16f) uniform writeonly image2D lit;

shared uint tile_depth_min_bits;  // positive floats order like their bit patterns
shared uint tile_depth_max_bits;
shared uint tile_light_count;
shared uint tile_lights[VERSOR_MAX_LIGHTS];

// Does the sphere (camera-space centre, radius) reach the camera-space plane through the origin
// with normal n (not normalized), on the side n points to?
bool sphere_reaches(vec3 centre, float radius, vec3 n) { return dot(n, centre) >= -radius * length(n); }

// Fills tile_lights / tile_light_count for this workgroup's tile. `depth` is this invocation's
// pixel depth (0: nothing drawn or outside the target). Call from all invocations.
void build_tile_light_list(float depth) {
  if (gl_LocalInvocationIndex == 0) {
    tile_depth_min_bits = floatBitsToUint(1.0);
    tile_depth_max_bits = 0u;
    tile_light_count = 0u;
  }
  barrier();
  if (depth > 0.0) {
    atomicMin(tile_depth_min_bits, floatBitsToUint(depth));
    atomicMax(tile_depth_max_bits, floatBitsToUint(depth));
  }
  barrier();
  float depth_max = uintBitsToFloat(tile_depth_max_bits);
  if (depth_max > 0.0) {  // a tile with nothing drawn needs no light
    vec4 projection = frame.camera.projection;
    float near_plane = projection.z;
    // Reverse-Z: distance along -z is near / depth.
    float distance_min = near_plane / depth_max;
    float distance_max = near_plane / uintBitsToFloat(tile_depth_min_bits);
    vec2 extent = vec2(frame.counts.yz);
    vec2 ndc_min = vec2(gl_WorkGroupID.xy * VERSOR_TILE_SIZE) / extent * 2.0 - 1.0;
    vec2 ndc_max = vec2((gl_WorkGroupID.xy + 1u) * VERSOR_TILE_SIZE) / extent * 2.0 - 1.0;
    // Inside the tile: ndc.x = x * px / -z within [ndc_min.x, ndc_max.x], ndc.y = y * py / z
    // within [ndc_min.y, ndc_max.y] (Vulkan's y points down), each a plane through the eye.
    vec3 planes[4] = vec3[4](vec3(projection.x, 0.0, ndc_min.x), vec3(-projection.x, 0.0, -ndc_max.x),
                             vec3(0.0, -projection.y, ndc_min.y), vec3(0.0, projection.y, -ndc_max.y));
    for (uint i = gl_LocalInvocationIndex; i < frame.counts.x; i += VERSOR_TILE_SIZE * VERSOR_TILE_SIZE) {
      vec4 sphere = light_spheres[i];
      bool reaches = sphere.w < 0.0;
      if (!reaches) {
        float distance = -sphere.z;
        reaches = distance + sphere.w >= distance_min && distance - sphere.w <= distance_max &&
                  sphere_reaches(sphere.xyz, sphere.w, planes[0]) && sphere_reaches(sphere.xyz, sphere.w, planes[1]) &&
                  sphere_reaches(sphere.xyz, sphere.w, planes[2]) && sphere_reaches(sphere.xyz, sphere.w, planes[3]);
      }
      if (reaches) tile_lights[atomicAdd(tile_light_count, 1u)] = i;
    }
  }
  barrier();
}

// The pixel's camera-space position from its depth (reverse-Z, infinite far plane): the inverse of
// project_perspective().
vec3 camera_space_from_depth(ivec2 pixel, float depth) {
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(frame.counts.yz) * 2.0 - 1.0;
  vec4 projection = frame.camera.projection;
  float distance = projection.z / depth;
  return vec3(ndc.x * distance / projection.x, -ndc.y * distance / projection.y, -distance);
}

// The same Phong sum as the forward passes, over the tile's lights, in world space.
vec3 shade_with_tile_lights(vec3 base, uint slot, vec3 n, vec3 world) {
  vec4 shading = shading_slots[slot];
  vec3 v = normalize(frame.eye.xyz - world);
  vec3 color = base * frame.ambient.rgb;
  for (uint k = 0u; k < tile_light_count; ++k) {
    GpuLight light = lights[tile_lights[k]];
    int type = int(light.position_type.w);
    vec3 l = normalize(type == VERSOR_LIGHT_DIRECTIONAL ? -light.direction_range.xyz : light.position_type.xyz - world);
    color += phong(base, shading.x, shading.y, n, l, v, light.color.rgb * light_attenuation(light, world));
  }
  return color;
}

// Reads this invocation's pixel (0 depth outside the target) and builds the tile's light list.
// Returns false when the invocation has nothing more to do (outside, or background written).
bool begin_tile_pixel(out ivec2 pixel, out float depth) {
  pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = all(lessThan(gl_GlobalInvocationID.xy, frame.counts.yz));
  depth = inside ? texelFetch(depth_map, pixel, 0).r : 0.0;
  build_tile_light_list(depth);
  if (!inside) return false;
  if (depth == 0.0) {
    imageStore(lit, pixel, vec4(frame.background.rgb, 1.0));
    return false;
  }
  return true;
}

// The base colour and shading slot the G-buffer pass wrote for the pixel.
vec3 gbuffer_base_color(ivec2 pixel, out uint slot) {
  vec4 texel = texelFetch(material_map, pixel, 0);
  slot = uint(texel.a * 255.0 + 0.5);
  return texel.rgb;
}

#endif
