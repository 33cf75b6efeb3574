#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/panel.h"
#include "shared/varyings.h"

layout(set = 0, binding = VERSOR_PANEL_BINDING_FONT) uniform sampler2D font;

layout(location = VERSOR_VARYING_PANEL_UV) in vec2 uv;
layout(location = VERSOR_VARYING_PANEL_COLOR) in vec4 color;
layout(location = 0) out vec4 out_color;

void main() {
  out_color = color * texture(font, uv);
}
