#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/panel.h"
#include "shared/varyings.h"

layout(set = 0, binding = VERSOR_PANEL_BINDING_FONT) uniform sampler2D font;

VERSOR_PANEL_VARYINGS(VERSOR_VARYING_IN)
layout(location = 0) out vec4 out_color;

void main() {
  out_color = in_color * texture(font, in_uv);
}
