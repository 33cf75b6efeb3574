// Bindings and structs of the reference pipeline (forward_tbn.*.glsl): the conventional way, with
// NORMAL and TANGENT vertex attributes and matrices made by GLM on the CPU. It shares nothing with
// the quaternion path but the light and material structs, so that comparing the two pictures
// tests the quaternion path against an independent one.
#ifndef VERSOR_SHARED_FORWARD_TBN_H
#define VERSOR_SHARED_FORWARD_TBN_H

#include "forward.h"
#include "prelude.h"

#define VERSOR_TBN_BINDING_POSITIONS 0  // vec4[]: position xyz
#define VERSOR_TBN_BINDING_NORMALS 1    // vec4[]: normal xyz
#define VERSOR_TBN_BINDING_TANGENTS 2   // vec4[]: tangent xyz, w = bitangent sign
#define VERSOR_TBN_BINDING_UVS 3        // vec2[]
#define VERSOR_TBN_BINDING_UVS1 4       // vec2[]
#define VERSOR_TBN_BINDING_NODES 5      // GpuNodeMatrices[]
#define VERSOR_TBN_BINDING_MATERIALS 6  // GpuMaterial[]
#define VERSOR_TBN_BINDING_FRAME 7      // GpuTbnFrame (uniform)
#define VERSOR_TBN_BINDING_BASE_COLOR 8
#define VERSOR_TBN_BINDING_NORMAL_MAP 9
#define VERSOR_TBN_BINDING_LIGHTS 10    // uniform GpuLight[VERSOR_MAX_LIGHTS]

VERSOR_SHARED_BEGIN

struct GpuNodeMatrices {
  mat4 model;   // node to world
  mat4 normal;  // inverse transpose of the model matrix's 3x3 part (in a mat4 for the layout)
};

struct GpuTbnFrame {
  mat4 view_projection;
  vec4 eye;  // world position of the camera
  vec4 ambient;
  uvec4 counts;  // x: lights in the light list
};

VERSOR_SHARED_END

#ifdef __cplusplus
VERSOR_CHECK_LAYOUT(versor::shader::GpuNodeMatrices, 128);
VERSOR_CHECK_LAYOUT(versor::shader::GpuTbnFrame, 64 + 16 + 32);
VERSOR_CHECK_OFFSET(versor::shader::GpuTbnFrame, counts, 96);
#endif

#endif
