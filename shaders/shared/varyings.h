// What each vertex stage hands its fragment stages, described once for both sides of every
// interface (GLSL only: the host never sees these). Each interface is a list of
// X(location, type, name); the vertex stage declares it with VERSOR_VARYING_OUT (out_name), the
// fragment stage with VERSOR_VARYING_IN (in_name):
//
//   VERSOR_FUR_VARYINGS(VERSOR_VARYING_OUT)
#ifndef VERSOR_SHARED_VARYINGS_H
#define VERSOR_SHARED_VARYINGS_H

#define VERSOR_VARYING_OUT(location_index, type, name) \
  layout(location = location_index) out type out_##name;
#define VERSOR_VARYING_IN(location_index, type, name) \
  layout(location = location_index) in type in_##name;

// forward.vert -> forward.frag: the direct tangent-space Phong path (section 2.5.2): the light and
// view vectors in tangent space, and the frame itself for what needs world space (the image-based
// light's lookups). VERSOR_FORWARD_LIGHT_SLOTS is shared/forward.h's.
#define VERSOR_FORWARD_VARYINGS(X) \
  X(0, vec4, uv) /* xy TEXCOORD_0, zw TEXCOORD_1 */ \
  X(1, vec3, view_tangent) /* towards the eye, tangent space, unnormalized */ \
  X(2, vec3, world) /* world position, for distance and cone falloff */ \
  X(3, vec3, light_tangent[VERSOR_FORWARD_LIGHT_SLOTS]) /* towards each light */ \
  X(3 + VERSOR_FORWARD_LIGHT_SLOTS, vec4, world_to_tangent) \
  X(4 + VERSOR_FORWARD_LIGHT_SLOTS, float, handedness) \
  X(5 + VERSOR_FORWARD_LIGHT_SLOTS, vec4, color) /* COLOR_0 */ \
  X(6 + VERSOR_FORWARD_LIGHT_SLOTS, vec4, uv23) /* TEXCOORD_2, _3 */

// surface_frame.vert -> forward_many.frag, gbuffer.frag: the frame itself travels.
#define VERSOR_FRAME_VARYINGS(X) \
  X(0, vec4, uv) /* xy TEXCOORD_0, zw TEXCOORD_1 */ \
  X(1, vec4, world_to_tangent) /* interpolated, normalized per fragment */ \
  X(2, float, handedness) \
  X(3, vec3, world) \
  X(4, vec4, color) /* COLOR_0 */ \
  X(5, vec4, uv23) /* TEXCOORD_2, TEXCOORD_3 */ \
  X(6, float, world_scale) /* the instance's uniform scale (a volume's thickness scales with it) */

// forward_tbn.vert -> forward_tbn.frag, gbuffer_tbn.frag: the reference pipeline's TBN.
#define VERSOR_TBN_VARYINGS(X) \
  X(0, vec4, uv) /* xy TEXCOORD_0, zw TEXCOORD_1 */ \
  X(1, vec3, world) \
  X(2, vec3, normal) /* world space */ \
  X(3, vec4, tangent) /* world space, w bitangent sign */ \
  X(4, vec4, color) /* COLOR_0 */ \
  X(5, vec4, uv23) /* TEXCOORD_2, TEXCOORD_3 */ \
  X(6, float, world_scale) /* the model matrix's (uniform) scale */

// shadow.vert, shadow_tbn.vert -> shadow.frag: what the alpha test reads.
#define VERSOR_SHADOW_VARYINGS(X) \
  X(0, vec4, uv) /* xy TEXCOORD_0, zw TEXCOORD_1 */ \
  X(1, vec4, uv23) /* TEXCOORD_2, TEXCOORD_3 */ \
  X(2, vec4, color) /* COLOR_0 */

// surface_bake.vert -> surface_bake.frag.
#define VERSOR_BAKE_VARYINGS(X) \
  X(0, vec3, world) \
  X(1, vec4, world_to_tangent) \
  X(2, float, handedness)

// fur.vert -> fur.frag.
#define VERSOR_FUR_VARYINGS(X) \
  X(0, vec3, world) \
  X(1, vec3, tangent) /* along the strand */ \
  X(2, float, u) /* root 0 to tip 1 */

// particles.vert -> particles.frag.
#define VERSOR_PARTICLE_VARYINGS(X) \
  X(0, vec3, world) \
  X(1, vec3, normal)

// background.vert -> background.frag.
#define VERSOR_BACKGROUND_VARYINGS(X) X(0, vec2, ndc)

// points_lines.vert -> points_lines.frag, surface_frames.vert -> surface_frames.frag.
#define VERSOR_POINTS_VARYINGS(X) X(0, vec4, color)
#define VERSOR_SURFACE_FRAMES_VARYINGS(X) X(0, vec3, color)

// panel.vert -> panel.frag.
#define VERSOR_PANEL_VARYINGS(X) \
  X(0, vec2, uv) \
  X(1, vec4, color)

#endif
