#version 460
#extension GL_GOOGLE_include_directive : require

// Frustum culling, one invocation per candidate: its mesh's bounding sphere moved by its node's
// spatial (rotation, uniform scale, translation: a sphere stays a sphere), tested against the
// view's side and near planes (and far, for an orthographic view) as sphere_in_view
// (engine/scene/view_culling.cpp) tests it; a kept candidate appends its batch's command.

#include "quat.glsl"
#include "shared/culling.h"

layout(local_size_x = VERSOR_CULL_GROUP) in;

layout(std430, set = 0, binding = VERSOR_CULL_BINDING_NODES) readonly buffer Nodes { GpuSpatial nodes[]; };
layout(std430, set = 0, binding = VERSOR_CULL_BINDING_CANDIDATES) readonly buffer Candidates { GpuCullCandidate candidates[]; };
layout(std430, set = 0, binding = VERSOR_CULL_BINDING_BATCHES) readonly buffer Batches { GpuCullBatch batches[]; };
layout(std430, set = 0, binding = VERSOR_CULL_BINDING_COMMANDS) writeonly buffer Commands { uint commands[]; };
layout(std430, set = 0, binding = VERSOR_CULL_BINDING_COUNTS) buffer Counts { uint counts[]; };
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

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= view.counts.x) return;
  GpuCullCandidate c = candidates[i];
  bool keep = c.sphere.w < 0.0;
  if (!keep) {
    GpuSpatial node = nodes[c.ids.x];
    keep = sphere_in_view(trans_for(c.sphere.xyz, node), c.sphere.w * node.position_scale.w);
  }
  if (!keep) return;
  GpuCullBatch b = batches[c.ids.y];
  uint slot = atomicAdd(counts[view.counts.z + c.ids.y], 1u);
  uint at = (view.counts.y + b.draw.y + slot) * VERSOR_CULL_COMMAND_WORDS;
  commands[at + 0u] = b.draw.x;  // indexCount
  commands[at + 1u] = 1u;        // instanceCount
  commands[at + 2u] = 0u;        // firstIndex
  commands[at + 3u] = 0u;        // vertexOffset
  commands[at + 4u] = c.ids.x;   // firstInstance: the node slot
}
