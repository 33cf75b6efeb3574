#version 460

// Oriented instances on a baked surface: each stick in its axis colour, unlit.

layout(location = 0) in vec3 in_color;
layout(location = 0) out vec4 out_color;

void main() { out_color = vec4(in_color, 1.0); }
