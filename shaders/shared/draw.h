// The bindings every mesh draw has, whichever tangent path draws it (the quaternion passes,
// shared/forward.h, and the reference ones, shared/forward_tbn.h add their vertex buffers): the
// view, the materials and their textures, the light list; and the draw's push constants. One
// push-descriptor set, set 0; engine/render/passes/draw_bindings.cpp fills it and binds the
// material's set 1.
#ifndef VERSOR_SHARED_DRAW_H
#define VERSOR_SHARED_DRAW_H

#include "environment.h"
#include "material.h"
#include "prelude.h"
#include "shadow.h"
#include "view.h"

#define VERSOR_DRAW_BINDING_VIEW 0       // GpuView (storage: never folded into shaders, docs/robustness.md)
#define VERSOR_DRAW_BINDING_MATERIALS 1  // GpuMaterial[]
#define VERSOR_DRAW_BINDING_LIGHTS 2     // uniform GpuLight[VERSOR_MAX_LIGHTS]
// KHR_materials_transmission: the opaque scene's picture, mip-mapped (TransmissionSource; a
// stand-in outside the blend pass). Bindings 4 to 10 are free (the material's textures are set 1:
// VERSOR_MATERIAL_TEXTURE_BINDINGS in shared/material.h).
#define VERSOR_DRAW_BINDING_TRANSMISSION 3
// The vertex buffers of each tangent path start here.
#define VERSOR_DRAW_BINDING_VERTICES 16

// The float TEXCOORD_0..3 streams (kUvSetCount, geometry/mesh.h) in a tangent path's list, at the
// bindings uv0..uv3 that path gives them.
#define VERSOR_UV_STREAM_BINDINGS(X, uv0, uv1, uv2, uv3) \
  X(uv0, storage_buffer, vertex, readonly, Uvs, vec2 uvs[]) \
  X(uv1, storage_buffer, vertex, readonly, Uvs1, vec2 uvs1[]) \
  X(uv2, storage_buffer, vertex, readonly, Uvs2, vec2 uvs2[]) \
  X(uv3, storage_buffer, vertex, readonly, Uvs3, vec2 uvs3[])

// The binding list every draw layout starts with (versor/gpu/binding_list.h, declared by
// draw_inputs.glsl): the view, the materials, the lights, the environment and the shadows; the
// material's textures are set 1 beside it. A tangent path's list adds its vertex buffers
// (VERSOR_FORWARD_BINDINGS, VERSOR_TBN_BINDINGS).
#define VERSOR_DRAW_BINDINGS(X) \
  VERSOR_VIEW_BINDING(X, VERSOR_DRAW_BINDING_VIEW, vertex_fragment) \
  X(VERSOR_DRAW_BINDING_MATERIALS, storage_buffer, fragment, readonly, Materials, GpuMaterial materials[]) \
  X(VERSOR_DRAW_BINDING_LIGHTS, uniform_buffer, fragment, , Lights, GpuLight lights[VERSOR_MAX_LIGHTS]) \
  X(VERSOR_DRAW_BINDING_TRANSMISSION, sampled_image, fragment, , sampler2D, transmission_source) \
  VERSOR_ENVIRONMENT_LIGHT_BINDINGS(X, fragment) \
  VERSOR_SHADOW_LOOKUP_BINDINGS(X, fragment, vertex_fragment)

// The background pass's binding list (background.frag.glsl): the view and the environment.
#define VERSOR_BACKGROUND_BINDINGS(X) \
  VERSOR_VIEW_BINDING(X, VERSOR_DRAW_BINDING_VIEW, fragment) \
  VERSOR_ENVIRONMENT_LIGHT_BINDINGS(X, fragment)

VERSOR_SHARED_BEGIN

// GpuDrawConstants.float_streams bits: what the quaternion path's vertex stage reads from float
// buffers rather than from the compact stream (shared/compact_vertex.h). 0: all compact.
#define VERSOR_FLOAT_FRAMES \
  1u                                // positions and frames: the float vertex format, and the
                                    // skinning and morph passes' outputs
#define VERSOR_FLOAT_ATTRIBUTES 2u  // UVs and colours: the float vertex format

struct GpuDrawConstants {
  uint node_index;
  uint material_index;
  uint float_streams;  // VERSOR_FLOAT_* bits
  uint shadow_view;    // the shadow pass: the view it renders (shared/shadow.h); else 0
};
VERSOR_CHECK_LAYOUT(GpuDrawConstants, 16);

VERSOR_SHARED_END

#endif
