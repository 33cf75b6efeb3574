// Bindings and structs of the forward pass (forward.vert.glsl / forward.frag.glsl) and the host
// code that feeds it (engine/render/forward_pass.cpp). One push descriptor set, set 0.
#ifndef VERSOR_SHARED_FORWARD_H
#define VERSOR_SHARED_FORWARD_H

#include "camera.h"
#include "prelude.h"
#include "spatial.h"

#define VERSOR_FORWARD_BINDING_POSITIONS 0  // vec4[]: position xyz, handedness w (+1 / -1)
#define VERSOR_FORWARD_BINDING_FRAMES 1     // vec4[]: tangent-frame quaternion (Algorithm 2.1)
#define VERSOR_FORWARD_BINDING_UVS 2        // vec2[]
#define VERSOR_FORWARD_BINDING_NODES 3      // GpuSpatial[]: node to world
#define VERSOR_FORWARD_BINDING_MATERIALS 4  // GpuMaterial[]
#define VERSOR_FORWARD_BINDING_FRAME 5      // GpuFrame (uniform)

// GpuMaterial.pattern values.
#define VERSOR_PATTERN_NONE 0
#define VERSOR_PATTERN_BUMPS 1  // procedural tangent-space normal map: a grid of raised domes

VERSOR_SHARED_BEGIN

struct GpuMaterial {
  vec4 base_color;  // linear RGB, a unused
  vec4 shading;     // x: specular strength, y: Phong exponent, z: normal-map strength, w: unused
  vec4 pattern;     // x: VERSOR_PATTERN_*, y: pattern cells per UV unit, z: checker contrast
};

struct GpuDirectionalLight {
  vec4 direction_to_light;  // world space, unit
  vec4 color;               // linear RGB radiance scale
};

struct GpuFrame {
  GpuCamera camera;
  GpuDirectionalLight light;
  vec4 ambient;  // linear RGB
};

struct GpuDrawConstants {
  uint node_index;
  uint material_index;
  uint reserved0;
  uint reserved1;
};

VERSOR_SHARED_END

#ifdef __cplusplus
VERSOR_CHECK_LAYOUT(versor::shader::GpuMaterial, 48);
VERSOR_CHECK_LAYOUT(versor::shader::GpuDirectionalLight, 32);
VERSOR_CHECK_LAYOUT(versor::shader::GpuFrame, 96);
VERSOR_CHECK_OFFSET(versor::shader::GpuFrame, light, 48);
VERSOR_CHECK_OFFSET(versor::shader::GpuFrame, ambient, 80);
VERSOR_CHECK_LAYOUT(versor::shader::GpuDrawConstants, 16);
#endif

#endif
