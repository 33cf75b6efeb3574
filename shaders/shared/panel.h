// The viewer's panel (Dear ImGui's draw lists) drawn by Versor's own pass
// (samples/versor-view/panel_pass.cpp, shaders/panel.vert.glsl): vertices read from a storage
// buffer as ImGui writes them (ImDrawVert: x, y, u, v as floats, then RGBA8 colour in sRGB; five
// 32-bit words), 16-bit indices, one font texture.
#ifndef VERSOR_SHARED_PANEL_H
#define VERSOR_SHARED_PANEL_H

#include "prelude.h"

#define VERSOR_PANEL_BINDING_VERTICES 0  // uint[]: VERSOR_PANEL_VERTEX_WORDS per vertex
#define VERSOR_PANEL_BINDING_FONT 1      // sampler2D: the font atlas (alpha in .a)

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_PANEL_BINDINGS(X) \
  X(VERSOR_PANEL_BINDING_VERTICES, storage_buffer, vertex, readonly, Vertices, uint words[]) \
  X(VERSOR_PANEL_BINDING_FONT, sampled_image, fragment, , sampler2D, font)
#define VERSOR_PANEL_VERTEX_WORDS 5

VERSOR_SHARED_BEGIN

struct GpuPanelDraw {
  vec4 transform;  // xy: scale, zw: offset, from ImGui's pixels to clip space
  uvec4 first;     // x: the draw list's first vertex in the buffer, yzw: 0
};
VERSOR_CHECK_LAYOUT(GpuPanelDraw, 32);

VERSOR_SHARED_END

#endif
