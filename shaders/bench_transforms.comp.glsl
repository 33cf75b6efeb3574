#version 460
#extension GL_GOOGLE_include_directive : require

// Chains of dependent transform operations, one chain per invocation, so that the time measures
// the arithmetic: combining (spatial_combine against mat4 * mat4) and applying to a point
// (trans_for against mat4 * vec4).

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/bench_transforms.h"

layout(local_size_x = VERSOR_BENCH_WORKGROUP_SIZE) in;

VERSOR_BENCH_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuBenchConstants constants; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= constants.count) return;
  vec4 result = vec4(0.0);
  if (constants.mode == VERSOR_BENCH_COMBINE_SPATIALS) {
    GpuSpatial x = spatials[2u * i], step = spatials[2u * i + 1u];
    for (uint k = 0u; k < constants.iterations; ++k) x = spatial_combine(step, x);
    result = x.rotation + x.position_scale;
  } else if (constants.mode == VERSOR_BENCH_COMBINE_MATRICES) {
    mat4 x = matrices[2u * i], step = matrices[2u * i + 1u];
    for (uint k = 0u; k < constants.iterations; ++k) x = step * x;
    result = x[0] + x[1] + x[2] + x[3];
  } else if (constants.mode == VERSOR_BENCH_APPLY_SPATIAL) {
    GpuSpatial s = spatials[2u * i];
    vec3 p = spatials[2u * i + 1u].position_scale.xyz;
    for (uint k = 0u; k < constants.iterations; ++k) p = trans_for(p, s);
    result = vec4(p, 1.0);
  } else {
    mat4 m = matrices[2u * i];
    vec3 p = matrices[2u * i + 1u][3].xyz;
    for (uint k = 0u; k < constants.iterations; ++k) p = (m * vec4(p, 1.0)).xyz;
    result = vec4(p, 1.0);
  }
  outputs[i] = result;
}
