#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/panel.h"

layout(set = 0, binding = VERSOR_PANEL_BINDING_FONT) uniform sampler2D font;

layout(location = 0) in vec2 uv;
layout(location = 1) in vec4 color;
layout(location = 0) out vec4 out_color;

void main() {
  out_color = color * texture(font, uv);
}
