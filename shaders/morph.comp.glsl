#version 460
#extension GL_GOOGLE_include_directive : require

// Morph targets (glTF 2.0 section 3.7.2.2) in a compute pass: position, normal and tangent plus
// the weighted sums of the targets' deltas. The quaternion pipeline morphs its frame's own normal
// and tangent and derives the frame again by Algorithm 2.1 (qframe_from_normal_tangent), taking
// the sign nearer the base frame's: the base mesh's hemisphere preprocessing made neighbouring
// base frames agree in sign, and following them keeps the morphed ones agreeing while the morph
// turns a frame by less than a right angle. CPU twin: versor::morph (engine/geometry/morphing.cpp).

#include "bindings.glsl"
#include "compact_vertex.glsl"
#include "quat.glsl"
#include "shared/morph.h"

layout(local_size_x = VERSOR_MORPH_WORKGROUP_SIZE) in;

VERSOR_MORPH_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuMorphConstants constants; };

void main() {
  uint v = gl_GlobalInvocationID.x;
  if (v >= constants.vertex_count) return;
  vec3 dp = vec3(0.0), dn = vec3(0.0), dt = vec3(0.0);
  for (uint k = 0u; k < constants.target_count; ++k) {
    float w = weights[k];
    if (w == 0.0) continue;
    uint at = 3u * (k * constants.vertex_count + v);
    dp += w * deltas[at].xyz;
    dn += w * deltas[at + 1u].xyz;
    dt += w * deltas[at + 2u].xyz;
  }
  vec4 position, q;
  if ((constants.inputs & VERSOR_MORPH_COMPACT_BASE) != 0u) {
    position = decode_compact_position_handedness(compact_vertices[v], compact_ranges);
    q = decode_compact_quaternion(compact_vertices[v]);
  } else {
    position = positions[v];
    q = frames[v];
  }
  float h = position.w;
  out_positions[v] = vec4(position.xyz + dp, h);
  vec3 n = qtangent_to_object(q, h, vec3(0.0, 0.0, 1.0));
  vec3 t = qtangent_to_object(q, h, vec3(1.0, 0.0, 0.0));
  vec3 morphed_n = n + dn, morphed_t = t + dt;
  // A morphed tangent along the morphed normal keeps the base tangent (the CPU twin does the same).
  vec3 t_perp = morphed_t - normalize(morphed_n) * dot(normalize(morphed_n), morphed_t);
  if (!(length(t_perp) > 1e-6 * length(morphed_t))) morphed_t = t;
  vec4 morphed_q = qframe_from_normal_tangent(morphed_n, morphed_t, h);
  out_frames[v] = dot(morphed_q, q) < 0.0 ? -morphed_q : morphed_q;
  if ((constants.inputs & VERSOR_MORPH_REFERENCE) != 0u) {
    out_normals[v] = vec4(normalize(normals[v].xyz + dn), 0.0);
    out_tangents[v] = vec4(tangents[v].xyz + dt, tangents[v].w);
  }
}
