// The surface bake (surface_bake.*.glsl: a mesh rasterized in UV space into textures of its
// world-space position and orientation) and the pass that places oriented instances on a baked
// surface (surface_frames.*.glsl). Host code: engine/render/surface_bake.cpp,
// surface_frames_pass.cpp.
#ifndef VERSOR_SHARED_SURFACE_BAKE_H
#define VERSOR_SHARED_SURFACE_BAKE_H

#include "forward.h"
#include "prelude.h"

// Bake outputs (fragment locations), both R32G32B32A32_SFLOAT.
#define VERSOR_BAKE_POSITION 0  // world position xyz, w: handedness (+1 / -1; 0 where no surface)
#define VERSOR_BAKE_ORIENTATION 1  // world-to-tangent quaternion, unit

// Surface frames pass bindings.
#define VERSOR_SURFACE_FRAMES_BINDING_POSITION 0     // sampler2D: the baked position
#define VERSOR_SURFACE_FRAMES_BINDING_ORIENTATION 1  // sampler2D: the baked orientation
#define VERSOR_SURFACE_FRAMES_BINDING_VIEW 2         // GpuView (uniform): the camera

VERSOR_SHARED_BEGIN

struct GpuBakeConstants {
  GpuDrawConstants draw;
  vec4 uv_rect;  // xy: the UV that maps to the first texel's corner, zw: to the last texel's far
                 // corner
};

struct GpuSurfaceFramesConstants {
  uvec4 grid;  // x: texels between samples, y: samples per row, z: samples per column, w: unused
  vec4 size;   // x: length of each axis stick, in world units
};

VERSOR_SHARED_END

#ifdef __cplusplus
VERSOR_CHECK_LAYOUT(versor::shader::GpuBakeConstants, 32);
VERSOR_CHECK_LAYOUT(versor::shader::GpuSurfaceFramesConstants, 32);
#endif

#endif
