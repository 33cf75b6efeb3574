// The image-based light every PBR pass reads, and the compute passes that prefilter it when an
// environment is loaded (engine/render/resources/environment.cpp): an equirectangular radiance image (+y
// up, u = 0.5 looking down -z), its diffuse irradiance as 9 spherical-harmonic coefficients, a
// GGX-prefiltered mip chain for specular light, and the split-sum BRDF table.
#ifndef VERSOR_SHARED_ENVIRONMENT_H
#define VERSOR_SHARED_ENVIRONMENT_H

#include "prelude.h"

// The specular chain: level k holds roughness k / (levels - 1), level 0 is this wide (and half as
// high), each next level half the size.
#define VERSOR_ENVIRONMENT_SPECULAR_LEVELS 6
#define VERSOR_ENVIRONMENT_SPECULAR_WIDTH 256
// GGX samples per specular texel, and per BRDF-table texel.
#define VERSOR_ENVIRONMENT_SPECULAR_SAMPLES 128
#define VERSOR_BRDF_TABLE_SAMPLES 256
// The sheen albedo (the table's third channel) is integrated on a grid of this many steps squared.
#define VERSOR_SHEEN_TABLE_STEPS 64
// The BRDF table is this many texels a side: x n.v, y roughness, texel centres at (i + 0.5) / size.
#define VERSOR_BRDF_TABLE_SIZE 32
// The irradiance projection reads the radiance image's level with at most this many texels across.
#define VERSOR_ENVIRONMENT_SH_WIDTH 64

// Where the environment's three inputs sit in the draw and deferred layouts.
#define VERSOR_ENVIRONMENT_BINDING_IRRADIANCE \
  12  // uniform vec4[9]: SH coefficients, cosine-convolved
#define VERSOR_ENVIRONMENT_BINDING_SPECULAR 13  // sampler2D: the prefiltered chain
#define VERSOR_ENVIRONMENT_BINDING_BRDF 14      // sampler2D: (scale, bias) of F0

// The environment's bindings in a lit pass's list, read by `stages` (environment_light.glsl reads
// them; its includer declares them with its pass's list).
#define VERSOR_ENVIRONMENT_LIGHT_BINDINGS(X, stages) \
  X(VERSOR_ENVIRONMENT_BINDING_IRRADIANCE, uniform_buffer, stages, , IrradianceBlock, GpuIrradiance irradiance) \
  X(VERSOR_ENVIRONMENT_BINDING_SPECULAR, sampled_image, stages, , sampler2D, environment_specular) \
  X(VERSOR_ENVIRONMENT_BINDING_BRDF, sampled_image, stages, , sampler2D, brdf_table)

// The prefiltering passes' own bindings.
#define VERSOR_PREFILTER_BINDING_SOURCE 0  // sampler2D: radiance, mip-mapped
#define VERSOR_PREFILTER_BINDING_OUTPUT 1  // image2D rgba16f: a specular level or the BRDF table
#define VERSOR_PREFILTER_BINDING_SH 2      // vec4[9] written by the irradiance pass

// The prefiltering passes' binding list (versor/gpu/binding_list.h), one layout for the three
// passes: the specular pass writes a level of the chain to `prefiltered`, the BRDF-table pass the
// table, and the irradiance pass its coefficients.
#define VERSOR_PREFILTER_BINDINGS(X) \
  X(VERSOR_PREFILTER_BINDING_SOURCE, sampled_image, compute, , sampler2D, source) \
  X(VERSOR_PREFILTER_BINDING_OUTPUT, storage_image, compute, writeonly, rgba16f, image2D prefiltered) \
  X(VERSOR_PREFILTER_BINDING_SH, storage_buffer, compute, writeonly, Irradiance, GpuIrradiance irradiance)

VERSOR_SHARED_BEGIN

struct GpuIrradiance {
  vec4 coefficients[9];  // rgb: A_l * L_lm for the real SH basis, band by band
};
VERSOR_CHECK_LAYOUT(GpuIrradiance, 144);

struct GpuPrefilterConstants {
  uvec4 size;       // x, y: output size, z: source mip levels, w: source level the SH pass reads
  vec4 parameters;  // x: roughness, y, z: source width and height at level 0
};
VERSOR_CHECK_LAYOUT(GpuPrefilterConstants, 32);

VERSOR_SHARED_END

#endif
