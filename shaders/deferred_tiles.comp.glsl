#version 460
#extension GL_GOOGLE_include_directive : require

// Tiled light culling, one invocation per VERSOR_TILE_SIZE square tile: the tile's depth range
// and its four side planes bound a box in camera space, and every light whose sphere of influence
// (the glTF range) reaches that box goes into the tile's list. Lights without a range, and
// directional lights, reach every tile; a tile with nothing drawn gets none. Works in camera space
// from the projection's four numbers, so both lighting variants use it. (One invocation per tile
// rather than a workgroup sharing the work: workgroup barriers are costly on CPU drivers.)

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/deferred.h"

layout(local_size_x = 8, local_size_y = 8) in;

// Declares the whole layout; this pass reads the view, the depth and the light spheres.
VERSOR_DEFERRED_BINDING_LIST(VERSOR_DECLARE_BINDING, writeonly, usampler2D)

// Does the sphere (camera-space centre, radius) reach the inside of the plane dot(n, p) + d = 0
// (plane = (n, d), n not normalized, pointing inside)?
bool sphere_reaches(vec4 sphere, vec4 plane) {
  return dot(plane.xyz, sphere.xyz) + plane.w >= -sphere.w * length(plane.xyz);
}

void main() {
  uvec2 extent = view.counts.zw;
  uvec2 tiles = (extent + VERSOR_TILE_SIZE - 1) / VERSOR_TILE_SIZE;
  uvec2 tile = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(tile, tiles))) return;
  uint list = (tile.y * tiles.x + tile.x) * VERSOR_TILE_LIST_STRIDE;

  uvec2 first = tile * VERSOR_TILE_SIZE;
  uvec2 last = min(first + VERSOR_TILE_SIZE, extent);
  float depth_min = 1.0, depth_max = 0.0;
  for (uint y = first.y; y < last.y; ++y) {
    for (uint x = first.x; x < last.x; ++x) {
      float depth = texelFetch(depth_map, ivec2(x, y), 0).r;
      if (depth > 0.0) {  // 0: nothing drawn (reverse-Z far)
        depth_min = min(depth_min, depth);
        depth_max = max(depth_max, depth);
      }
    }
  }
  uint count = 0u;
  if (depth_max > 0.0) {
    vec4 projection = view.camera.projection;
    // Reverse-Z: the nearest depth is the largest.
    float distance_min = view_distance(depth_max, projection);
    float distance_max = view_distance(depth_min, projection);
    vec2 ndc_min = vec2(first) / vec2(extent) * 2.0 - 1.0;
    vec2 ndc_max = vec2(first + VERSOR_TILE_SIZE) / vec2(extent) * 2.0 - 1.0;
    // Inside the tile: ndc.x = x * px / -z within [ndc_min.x, ndc_max.x] and ndc.y = y * py / z
    // within [ndc_min.y, ndc_max.y] (Vulkan's y points down): four planes through the eye. For an
    // orthographic camera, ndc.x = x * px and ndc.y = -y * py: four planes parallel to -z.
    vec4 left, right, top, bottom;
    if (orthographic(projection)) {
      left = vec4(projection.x, 0.0, 0.0, -ndc_min.x);
      right = vec4(-projection.x, 0.0, 0.0, ndc_max.x);
      top = vec4(0.0, -projection.y, 0.0, -ndc_min.y);
      bottom = vec4(0.0, projection.y, 0.0, ndc_max.y);
    } else {
      left = vec4(projection.x, 0.0, ndc_min.x, 0.0);
      right = vec4(-projection.x, 0.0, -ndc_max.x, 0.0);
      top = vec4(0.0, -projection.y, ndc_min.y, 0.0);
      bottom = vec4(0.0, projection.y, -ndc_max.y, 0.0);
    }
    for (uint i = 0u; i < view.counts.y; ++i) {
      vec4 sphere = light_spheres[i];
      bool reaches = sphere.w < 0.0;
      if (!reaches) {
        float distance = -sphere.z;
        reaches = distance + sphere.w >= distance_min && distance - sphere.w <= distance_max &&
                  sphere_reaches(sphere, left) && sphere_reaches(sphere, right) &&
                  sphere_reaches(sphere, top) && sphere_reaches(sphere, bottom);
      }
      if (reaches) tile_lights[list + 1u + count++] = i;
    }
  }
  tile_lights[list] = count;
}
