// The bindings every mesh draw has, whichever tangent path draws it (the quaternion passes,
// shared/forward.h, and the reference ones, shared/forward_tbn.h add their vertex buffers): the
// view, the materials and their textures, the light list; and the draw's push constants. One
// push-descriptor set, set 0; engine/render/passes/draw_bindings.cpp fills it.
#ifndef VERSOR_SHARED_DRAW_H
#define VERSOR_SHARED_DRAW_H

#include "material.h"
#include "prelude.h"
#include "view.h"

#define VERSOR_DRAW_BINDING_VIEW 0       // GpuView (storage: never folded into shaders, docs/robustness.md)
#define VERSOR_DRAW_BINDING_MATERIALS 1  // GpuMaterial[]
#define VERSOR_DRAW_BINDING_LIGHTS 2     // uniform GpuLight[VERSOR_MAX_LIGHTS]
// The material's textures, one combined image sampler each: binding
// VERSOR_DRAW_BINDING_TEXTURES + VERSOR_TEXTURE_* (defaults where the material has none).
#define VERSOR_DRAW_BINDING_TEXTURES 3
// The vertex buffers of each tangent path start here.
#define VERSOR_DRAW_BINDING_VERTICES 16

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

VERSOR_SHARED_END

#ifdef __cplusplus
VERSOR_CHECK_LAYOUT(versor::shader::GpuDrawConstants, 16);
#endif

#endif
