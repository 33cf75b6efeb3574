#version 460
#extension GL_GOOGLE_include_directive : require

// One step of every strand (one invocation each, root to tip): the root at its baked texel (the
// surface of this frame's pose), then each point moved by Verlet integration (gravity, damping),
// pulled `stiffness` of the way towards its rest point in the root's current surface frame, and
// put at its segment's length from the point before (follow the leader). The first step grows the
// strands into their rest shapes instead. The CPU twin is engine/scene/fur_simulation.cpp.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/fur.h"

layout(local_size_x = VERSOR_FUR_GROUP) in;

VERSOR_FUR_STEP_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform StepBlock { GpuFurStep step; };

const float kTurn = 6.28318531;

// The rest shape in the root's tangent space (z: the normal, x: the tangent), u from 0 (root) to
// 1 (tip): a helix about the axis leaning from the normal towards the tangent.
vec3 rest_local(float len, float phase, float u) {
  float lean = step.shape.z;
  vec3 axis = vec3(sin(lean), 0.0, cos(lean));
  vec3 across = vec3(cos(lean), 0.0, -sin(lean));
  vec3 side = vec3(0.0, 1.0, 0.0);
  float a = phase + kTurn * step.shape.y * u;
  return len * (u * axis + step.shape.x * ((cos(a) - cos(phase)) * across + (sin(a) - sin(phase)) * side));
}

ivec2 texel_at(uint texel) { return ivec2(texel % step.counts.w, texel / step.counts.w); }

vec3 rest_point(GpuStrand strand, float u) {
  ivec2 at = texel_at(strand.root.x);
  vec4 position = texelFetch(baked_position, at, 0);
  vec4 world_to_tangent = texelFetch(baked_orientation, at, 0);
  float h = position.w >= 0.0 ? 1.0 : -1.0;
  return position.xyz + qtangent_to_object(world_to_tangent, h, rest_local(strand.shape.x, strand.shape.y, u));
}

void main() {
  uint s = gl_GlobalInvocationID.x;
  if (s >= step.counts.x) return;
  GpuStrand strand = strands[s];
  GpuStrand leader = strands[strand.root.y];
  bool clumped = step.shape.w > 0.0 && strand.root.y != s;
  bool grow = step.counts.z == VERSOR_FUR_GROW;
  uint n = step.counts.y + 1u, first = s * n;
  float dt = step.step.x, keep = exp(-step.forces.w * dt);
  vec3 root = texelFetch(baked_position, texel_at(strand.root.x), 0).xyz;
  points[first] = GpuStrandPoint(vec4(root, 0.0), vec4(root, 0.0));
  vec3 before = root, rest_before = root;
  for (uint j = 1u; j < n; ++j) {
    float u = float(j) / float(step.counts.y);
    vec3 rest = rest_point(strand, u);
    if (clumped) rest += (step.shape.w * u) * (rest_point(leader, u) - rest);
    vec3 p = rest;
    GpuStrandPoint now = points[first + j];
    if (!grow) {
      p = now.position.xyz + (now.position.xyz - now.previous.xyz) * keep + step.forces.xyz * (dt * dt);
      p += step.step.y * (rest - p);
    }
    vec3 d = p - before;
    float len = length(d);
    vec3 direction = len > 0.0 ? d / len : normalize(rest - rest_before);
    p = before + direction * strand.shape.z;
    points[first + j] = GpuStrandPoint(vec4(p, 0.0), vec4(grow ? p : now.position.xyz, 0.0));
    before = p;
    rest_before = rest;
  }
}
