#version 460
#extension GL_GOOGLE_include_directive : require

// One level of the specular chain: for each texel's direction r, the radiance image convolved
// with the GGX lobe of the level's roughness around r (n = v = r, the split-sum approximation),
// importance-sampled, each sample read from the radiance mip whose texels match the sample's
// solid angle so that few samples do not alias.

#include "bindings.glsl"
#include "environment.glsl"
#include "shared/environment.h"

layout(local_size_x = 8, local_size_y = 8) in;

VERSOR_PREFILTER_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform Constants { GpuPrefilterConstants constants; };

void main() {
  uvec2 texel = gl_GlobalInvocationID.xy;
  if (any(greaterThanEqual(texel, constants.size.xy))) return;
  vec3 r = equirect_direction((vec2(texel) + 0.5) / vec2(constants.size.xy));
  float roughness = constants.parameters.x;
  vec2 source_size = constants.parameters.yz;
  float max_level = float(constants.size.z - 1u);
  vec3 color;
  if (roughness == 0.0) {
    // A mirror: the radiance itself, at the mip that matches this level's texels.
    color = textureLod(source, equirect_uv(r), log2(source_size.x / float(constants.size.x))).rgb;
  } else {
    float alpha = roughness * roughness;
    float texel_solid_angle = 4.0 * kPi / (source_size.x * source_size.y);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    const uint n = VERSOR_ENVIRONMENT_SPECULAR_SAMPLES;
    for (uint i = 0u; i < n; ++i) {
      vec3 h = ggx_half_vector(hammersley(i, n), r, alpha);
      vec3 l = 2.0 * dot(r, h) * h - r;
      float n_dot_l = dot(r, l);
      if (n_dot_l <= 0.0) continue;
      // pdf(l) = D(h) (n.h) / (4 v.h), and n = v here: D / 4.
      float pdf = ggx_distribution(max(dot(r, h), 0.0), alpha) / 4.0;
      float sample_solid_angle = 1.0 / (float(n) * pdf + 1e-6);
      float lod = clamp(0.5 * log2(sample_solid_angle / texel_solid_angle) + 1.0, 0.0, max_level);
      sum += textureLod(source, equirect_uv(l), lod).rgb * n_dot_l;
      weight += n_dot_l;
    }
    color = sum / max(weight, 1e-6);
  }
  imageStore(prefiltered, ivec2(texel), vec4(color, 1.0));
}
