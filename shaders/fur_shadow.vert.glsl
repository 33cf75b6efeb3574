#version 460
#extension GL_GOOGLE_include_directive : require

// Fur into a shadow view: the same ribbons (fur_ribbon.glsl), facing the light, through the
// view's spatial and projection numbers as shadow.vert puts every caster.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/fur.h"
#include "shared/shadow.h"

VERSOR_FUR_DRAW_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform DrawBlock { GpuFurDraw draw; };

// Towards the light: its position for a perspective view, back along the view for a cascade.
vec3 toward_viewer(vec3 world) {
  GpuShadowView s = shadows.views[draw.counts.z];
  vec3 back = qrot(s.light_to_world.rotation, vec3(0.0, 0.0, 1.0));
  return uint(s.texel_range.w) == VERSOR_SHADOW_CASCADE ? back : s.light_to_world.position_scale.xyz - world;
}

#include "fur_ribbon.glsl"

void main() {
  RibbonVertex v = ribbon_vertex(gl_InstanceIndex, gl_VertexIndex);
  GpuShadowView s = shadows.views[draw.counts.z];
  gl_Position = project_view(trans_inv(v.world, s.light_to_world), s.projection);
}
