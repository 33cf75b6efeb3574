#version 460
#extension GL_GOOGLE_include_directive : require

// Frustum culling, one invocation per candidate: its mesh's bounding sphere moved by its node's
// spatial (rotation, uniform scale, translation: a sphere stays a sphere), tested against the
// view's side and near planes (and far, for an orthographic view) as sphere_in_view
// (engine/scene/view_culling.cpp) tests it; a kept candidate appends its batch's command. The
// camera's two occlusion phases (shared/culling.h) also read and write each candidate's
// visibility and test the sphere against the depth pyramid (shared/depth_pyramid.h). A kept copy
// of a mesh with levels of detail is drawn at the coarsest level that looks the same.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/culling.h"
#include "shared/depth_pyramid.h"

layout(local_size_x = VERSOR_CULL_GROUP) in;

VERSOR_CULL_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform ViewBlock { GpuCullView view; };

bool sphere_in_view(vec3 world, float r) {
  vec3 c = trans_inv(world, view.view_to_world);
  float d = -c.z;
  vec4 p = view.projection;
  if (orthographic(p)) {
    float far = p.w / p.z, near = (p.w - 1.0) / p.z;
    return abs(c.x) * p.x <= 1.0 + r * p.x && abs(c.y) * p.y <= 1.0 + r * p.y && d >= near - r && d <= far + r;
  }
  return abs(c.x) * p.x - d <= r * sqrt(p.x * p.x + 1.0) && abs(c.y) * p.y - d <= r * sqrt(p.y * p.y + 1.0) &&
         d >= p.z - r;
}

// Whether a caster can shadow anything the camera sees: the sphere swept away from the light
// (along the shadow view's axis for an orthographic view, a directional light's; away from its
// position for a perspective one) is not wholly outside one of the camera's planes, and does not
// move towards its inside. C++ twin: versor::shadow_reaches_view (view_culling.h).
bool shadow_reaches_camera(vec3 world, float r) {
  vec3 away;
  if (orthographic(view.projection)) {
    away = qrot(view.view_to_world.rotation, vec3(0.0, 0.0, -1.0));
  } else {
    vec3 a = world - view.view_to_world.position_scale.xyz;
    float l = length(a);
    if (l <= r) return true;  // around the light: it shadows every way
    away = a / l;
  }
  vec3 c = trans_inv(world, camera.camera_to_world);
  vec3 dir = qrot_inv(camera.camera_to_world.rotation, away);
  vec4 p = camera.projection;
  vec4 planes[6];  // inward unit normal, offset: signed distance dot(n, c) + offset
  int count;
  if (orthographic(p)) {
    planes[0] = vec4(-1.0, 0.0, 0.0, 1.0 / p.x);
    planes[1] = vec4(1.0, 0.0, 0.0, 1.0 / p.x);
    planes[2] = vec4(0.0, -1.0, 0.0, 1.0 / p.y);
    planes[3] = vec4(0.0, 1.0, 0.0, 1.0 / p.y);
    planes[4] = vec4(0.0, 0.0, -1.0, -(p.w - 1.0) / p.z);
    planes[5] = vec4(0.0, 0.0, 1.0, p.w / p.z);
    count = 6;
  } else {
    float kx = inversesqrt(p.x * p.x + 1.0), ky = inversesqrt(p.y * p.y + 1.0);
    planes[0] = vec4(-p.x * kx, 0.0, -kx, 0.0);
    planes[1] = vec4(p.x * kx, 0.0, -kx, 0.0);
    planes[2] = vec4(0.0, -p.y * ky, -ky, 0.0);
    planes[3] = vec4(0.0, p.y * ky, -ky, 0.0);
    planes[4] = vec4(0.0, 0.0, -1.0, -p.z);
    count = 5;
  }
  for (int k = 0; k < count; ++k)
    if (dot(planes[k].xyz, c) + planes[k].w < -r && dot(planes[k].xyz, dir) <= 0.0) return false;
  return true;
}

// The pixel range [lo, hi] (inclusive, clamped to the target) that the view-space sphere (c, r)
// may cover along one axis whose projection number is p (NDC = p x / d, d the distance along -z,
// or p x for an orthographic view), and `flip` for y (Vulkan's NDC y points down).
uvec2 pixel_span(float x, float d, float r, float p, float size, bool flip, bool ortho) {
  float lo, hi;
  if (ortho) {
    lo = (x - r) * p;
    hi = (x + r) * p;
  } else {
    // The two tangents from the eye to the circle of radius r at (x, d), with d > r.
    float centre = atan(x, d), half_angle = asin(min(r / length(vec2(x, d)), 1.0));
    lo = tan(centre - half_angle) * p;
    hi = tan(centre + half_angle) * p;
  }
  if (flip) {
    float t = lo;
    lo = -hi;
    hi = -t;
  }
  float a = clamp((lo * 0.5 + 0.5) * size, 0.0, size - 1.0);
  float b = clamp((hi * 0.5 + 0.5) * size, 0.0, size - 1.0);
  return uvec2(uint(a), uint(b));
}

// True when the sphere lies wholly behind what the pyramid holds (every pixel it may cover has
// depth nearer than the sphere's nearest point). A sphere that reaches the near plane is never
// hidden.
bool hidden(vec3 world, float r) {
  vec3 c = trans_inv(world, view.view_to_world);
  float d = -c.z;
  vec4 p = view.projection;
  bool ortho = orthographic(p);
  r *= 1.0001;  // rounding in moving the sphere
  float nearest;  // the sphere's nearest point's depth (reverse-Z: larger is nearer)
  if (ortho) {
    nearest = p.w - (d - r) * p.z;
  } else {
    if (d - r <= p.z) return false;
    nearest = p.z / (d - r);
  }
  vec2 size = vec2(view.occlusion.xy);
  uvec2 xs = pixel_span(c.x, d, r, p.x, size.x, false, ortho);
  uvec2 ys = pixel_span(c.y, d, r, p.y, size.y, true, ortho);
  // The lowest level where the span covers at most two texels each way: those hold every pixel.
  uint level = 0u;
  while (level + 1u < view.occlusion.z &&
         ((xs.y >> level) - (xs.x >> level) > 1u || (ys.y >> level) - (ys.x >> level) > 1u))
    ++level;
  uvec2 lo = uvec2(xs.x, ys.x) >> level, hi = uvec2(xs.y, ys.y) >> level;
  if (hi.x - lo.x > 1u || hi.y - lo.y > 1u) return false;  // the pyramid is too short for it
  int l = int(level);
  float farthest = min(min(texelFetch(pyramid, ivec2(lo), l).r, texelFetch(pyramid, ivec2(hi.x, lo.y), l).r),
                       min(texelFetch(pyramid, ivec2(lo.x, hi.y), l).r, texelFetch(pyramid, ivec2(hi), l).r));
  return nearest < farthest;
}

// The coarsest level of candidate c's batch whose error, seen from the view at the distance of
// the sphere's nearest point, covers at most view.lod.y pixels.
uint level_of_detail(GpuCullCandidate c, uint batch) {
  GpuSpatial node = nodes[c.ids.x];
  float r = c.sphere.w * node.position_scale.w;
  vec3 centre = trans_inv(trans_for(c.sphere.xyz, node), view.view_to_world);
  float per_unit = view.lod.x * node.position_scale.w;  // pixels per mesh unit at distance 1
  if (!orthographic(view.projection)) per_unit /= max(-centre.z - r, view.projection.z);
  for (uint next = batches[batch].draw.w; next != VERSOR_CULL_NO_LEVEL; next = batches[batch].draw.w) {
    if (batches[next].lod.x * per_unit > view.lod.y) break;
    batch = next;
  }
  return batch;
}

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= view.counts.x) return;
  GpuCullCandidate c = candidates[i];
  uint mode = view.occlusion.w;
  bool always = c.sphere.w < 0.0;
  bool keep = always;
  if (mode == VERSOR_CULL_LATE && always) return;  // drawn early
  if (!keep) {
    if (mode == VERSOR_CULL_EARLY && visible[i] == 0u) return;
    GpuSpatial node = nodes[c.ids.x];
    vec3 centre = trans_for(c.sphere.xyz, node);
    float radius = c.sphere.w * node.position_scale.w;
    keep = sphere_in_view(centre, radius);
    if (mode == VERSOR_CULL_CASTERS) keep = keep && shadow_reaches_camera(centre, radius);
    if (mode == VERSOR_CULL_LATE) {
      bool shows = keep && !hidden(centre, radius);
      keep = shows && visible[i] == 0u;  // what the early phase drew is drawn
      visible[i] = shows ? 1u : 0u;
    } else if (mode == VERSOR_CULL_FIRST) {
      visible[i] = keep ? 1u : 0u;
    }
  }
  if (!keep) return;
  uint batch = c.ids.y;
  if (!always && view.lod.y > 0.0) batch = level_of_detail(c, batch);
  GpuCullBatch b = batches[batch];
  uint slot = atomicAdd(counts[view.counts.z + batch], 1u);
  uint at = (view.counts.y + b.draw.y + slot) * VERSOR_CULL_COMMAND_WORDS;
  commands[at + 0u] = b.draw.x;  // indexCount
  commands[at + 1u] = 1u;        // instanceCount
  commands[at + 2u] = 0u;        // firstIndex
  commands[at + 3u] = 0u;        // vertexOffset
  commands[at + 4u] = c.ids.x;   // firstInstance: the node slot
}
