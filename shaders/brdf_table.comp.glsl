#version 460
#extension GL_GOOGLE_include_directive : require

// The split-sum BRDF table (Karis 2013): for n.v along x and roughness along y, the scale A and
// bias B with which the prefiltered light times (F0 * A + B) is the GGX specular integral, using
// the same Smith height-correlated visibility as brdf.glsl; and in the third channel the
// directional albedo E of KHR_materials_sheen's lobe (white): its integral of D V (n.l) over the
// hemisphere, which scales the layers under the sheen.

#include "bindings.glsl"
#include "environment.glsl"
#include "shared/environment.h"

layout(local_size_x = 8, local_size_y = 8) in;

VERSOR_PREFILTER_BINDINGS(VERSOR_DECLARE_BINDING)

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, uvec2(VERSOR_BRDF_TABLE_SIZE)))) return;
  float n_dot_v = (float(texel.x) + 0.5) / float(VERSOR_BRDF_TABLE_SIZE);
  float roughness = (float(texel.y) + 0.5) / float(VERSOR_BRDF_TABLE_SIZE);
  float alpha = roughness * roughness;
  vec3 n = vec3(0.0, 0.0, 1.0);
  vec3 v = vec3(sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
  vec2 ab = vec2(0.0);
  const uint samples = VERSOR_BRDF_TABLE_SAMPLES;
  for (uint i = 0u; i < samples; ++i) {
    vec3 h = ggx_half_vector(hammersley(i, samples), n, alpha);
    vec3 l = 2.0 * dot(v, h) * h - v;
    float n_dot_l = l.z, n_dot_h = max(h.z, 0.0), v_dot_h = max(dot(v, h), 0.0);
    if (n_dot_l <= 0.0 || n_dot_h <= 0.0) continue;
    // f * (n.l) / pdf with pdf = D (n.h) / (4 v.h): D cancels.
    float g = smith_visibility(n_dot_l, n_dot_v, alpha) * 4.0 * n_dot_l * v_dot_h / n_dot_h;
    float fc = pow(1.0 - v_dot_h, 5.0);
    ab += vec2((1.0 - fc) * g, fc * g);
  }
  // The sheen lobe is wide: a midpoint grid over the hemisphere, uniform in cos(theta) and phi
  // (solid angle 2 pi / cells each).
  const uint steps = VERSOR_SHEEN_TABLE_STEPS;
  float sheen = 0.0;
  for (uint i = 0u; i < steps; ++i) {
    float cos_theta = (float(i) + 0.5) / float(steps), sin_theta = sqrt(1.0 - cos_theta * cos_theta);
    for (uint j = 0u; j < steps; ++j) {
      float phi = 2.0 * kPi * (float(j) + 0.5) / float(steps);
      sheen += sheen_lobe(roughness, n, vec3(sin_theta * cos(phi), sin_theta * sin(phi), cos_theta), v);
    }
  }
  sheen *= 2.0 * kPi / float(steps * steps);
  imageStore(prefiltered, ivec2(texel), vec4(ab / float(samples), sheen, 1.0));
}
