#version 460
#extension GL_GOOGLE_include_directive : require

#include "bindings.glsl"
#include "shared/panel.h"
#include "shared/varyings.h"

VERSOR_PANEL_BINDINGS(VERSOR_DECLARE_BINDING)

VERSOR_PANEL_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() {
  out_color = in_color * texture(font, in_uv);
}
