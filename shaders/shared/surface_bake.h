// The surface bake (surface_bake.*.glsl: a mesh rasterized in UV space into textures of its
// world-space position and orientation) and the pass that places oriented instances on a baked
// surface (surface_frames.*.glsl). Host code: engine/render/effects/surface_bake.cpp,
// surface_frames_pass.cpp.
#ifndef VERSOR_SHARED_SURFACE_BAKE_H
#define VERSOR_SHARED_SURFACE_BAKE_H

#include "forward.h"
#include "prelude.h"

// Bake outputs (fragment locations): position and orientation R32G32B32A32_SFLOAT, area R32_SFLOAT.
#define VERSOR_BAKE_POSITION 0  // world position xyz, w: handedness (+1 / -1; 0 where no surface)
#define VERSOR_BAKE_ORIENTATION 1  // world-to-tangent quaternion, unit
#define VERSOR_BAKE_AREA 2         // the world area the texel covers on its triangle (0: none)

// Surface frames pass bindings.
#define VERSOR_SURFACE_FRAMES_BINDING_POSITION 0     // sampler2D: the baked position
#define VERSOR_SURFACE_FRAMES_BINDING_ORIENTATION 1  // sampler2D: the baked orientation
#define VERSOR_SURFACE_FRAMES_BINDING_VIEW 2         // GpuView (uniform): the camera

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_SURFACE_FRAMES_BINDINGS(X) \
  X(VERSOR_SURFACE_FRAMES_BINDING_POSITION, sampled_image, vertex, , sampler2D, baked_position) \
  X(VERSOR_SURFACE_FRAMES_BINDING_ORIENTATION, sampled_image, vertex, , sampler2D, baked_orientation) \
  VERSOR_VIEW_BINDING(X, VERSOR_SURFACE_FRAMES_BINDING_VIEW, vertex)

// Surface sampling pass bindings (surface_samples.comp.glsl, surface_sampling.glsl).
#define VERSOR_SURFACE_SAMPLING_BINDING_TEXELS 0       // uint[]: AreaDistribution::texels
#define VERSOR_SURFACE_SAMPLING_BINDING_CUMULATIVE 1   // uint[]: AreaDistribution::cumulative
#define VERSOR_SURFACE_SAMPLING_BINDING_POSITION 2     // sampler2D: the baked position
#define VERSOR_SURFACE_SAMPLING_BINDING_ORIENTATION 3  // sampler2D: the baked orientation
#define VERSOR_SURFACE_SAMPLING_BINDING_SAMPLES 4      // GpuSurfaceSample[]: the output

// The inputs every pass that samples a baked surface has (surface_sampling.glsl), in its binding
// list (versor/gpu/binding_list.h, shaders/bindings.glsl); the surface samples pass adds its output.
#define VERSOR_SURFACE_SAMPLING_INPUT_BINDINGS(X) \
  X(VERSOR_SURFACE_SAMPLING_BINDING_TEXELS, storage_buffer, compute, readonly, SurfaceTexels, uint surface_texels[]) \
  X(VERSOR_SURFACE_SAMPLING_BINDING_CUMULATIVE, storage_buffer, compute, readonly, SurfaceCumulative, uint surface_cumulative[]) \
  X(VERSOR_SURFACE_SAMPLING_BINDING_POSITION, sampled_image, compute, , sampler2D, baked_position) \
  X(VERSOR_SURFACE_SAMPLING_BINDING_ORIENTATION, sampled_image, compute, , sampler2D, baked_orientation)

// The surface samples pass's list.
#define VERSOR_SURFACE_SAMPLES_BINDINGS(X) \
  VERSOR_SURFACE_SAMPLING_INPUT_BINDINGS(X) \
  X(VERSOR_SURFACE_SAMPLING_BINDING_SAMPLES, storage_buffer, compute, writeonly, Samples, GpuSurfaceSample samples[])
#define VERSOR_SURFACE_SAMPLING_GROUP 64

VERSOR_SHARED_BEGIN

struct GpuBakeConstants {
  GpuDrawConstants draw;
  vec4 uv_rect;  // xy: the UV that maps to the first texel's corner, zw: to the last texel's far
                 // corner
};
VERSOR_CHECK_LAYOUT(GpuBakeConstants, 32);

struct GpuSurfaceFramesConstants {
  uvec4 grid;  // x: texels between samples, y: samples per row, z: samples per column, w: unused
  vec4 size;   // x: length of each axis stick, in world units
};
VERSOR_CHECK_LAYOUT(GpuSurfaceFramesConstants, 32);

struct GpuSurfaceSamplingConstants {
  uvec4 counts;  // x: samples, y: covered texels, z: seed, w: the bake's width in texels
};
VERSOR_CHECK_LAYOUT(GpuSurfaceSamplingConstants, 16);

// One point drawn on the surface: its baked texel's values.
struct GpuSurfaceSample {
  vec4 position;     // world xyz, w: handedness
  vec4 orientation;  // world-to-tangent quaternion
  uvec4 texel;       // x: the texel (row by row), y: its index among the covered texels
};
VERSOR_CHECK_LAYOUT(GpuSurfaceSample, 48);

VERSOR_SHARED_END

#endif
