#version 460
#extension GL_GOOGLE_include_directive : require

// The panel's vertices, pulled from ImGui's own vertex layout (shared/panel.h); its colours are
// sRGB, made linear here because the target is an sRGB image that encodes them again.

#include "bindings.glsl"
#include "shared/panel.h"
#include "shared/varyings.h"

VERSOR_PANEL_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform DrawBlock { GpuPanelDraw draw; };

VERSOR_PANEL_VARYINGS(VERSOR_VARYING_OUT)

void main() {
  uint at = (draw.first.x + uint(gl_VertexIndex)) * VERSOR_PANEL_VERTEX_WORDS;
  vec2 position = vec2(uintBitsToFloat(words[at]), uintBitsToFloat(words[at + 1u]));
  out_uv = vec2(uintBitsToFloat(words[at + 2u]), uintBitsToFloat(words[at + 3u]));
  vec4 srgb = unpackUnorm4x8(words[at + 4u]);
  out_color = vec4(pow(srgb.rgb, vec3(2.2)), srgb.a);
  gl_Position = vec4(position * draw.transform.xy + draw.transform.zw, 0.0, 1.0);
}
