#version 460
#extension GL_GOOGLE_include_directive : require

// Particles as oriented quads: instance = particle slot, six vertices = two triangles in the plane
// of the particle's frame (its x and y axes, turned by its quaternion), size across. A particle
// shrinks to nothing over the last quarter of its life; dead ones and unused slots are put
// outside the clip volume.

#include "bindings.glsl"
#include "quat.glsl"
#include "shared/particles.h"
#include "shared/varyings.h"
#include "shared/view.h"

VERSOR_PARTICLES_DRAW_BINDINGS(VERSOR_DECLARE_BINDING)
layout(push_constant) uniform DrawBlock { GpuParticleDraw draw; };

VERSOR_PARTICLE_VARYINGS(VERSOR_VARYING_OUT)

const vec2 kCorners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  GpuParticle p = particles[gl_InstanceIndex];
  float age = p.position_age.w, life = p.velocity_life.w;
  if (!(age < life)) {
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    return;
  }
  float fade = clamp((life - age) / (0.25 * life), 0.0, 1.0);
  vec2 c = kCorners[gl_VertexIndex] * (0.5 * p.spin_size.w * fade);
  vec3 world = p.position_age.xyz + qrot(p.rotation, vec3(c, 0.0));
  out_world = world;
  out_normal = qrot(p.rotation, vec3(0.0, 0.0, 1.0));
  gl_Position = project_view(trans_inv(world, view.camera.camera_to_world), view.camera.projection);
}
