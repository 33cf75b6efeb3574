// The locations of what each vertex stage hands its fragment stages, named once for both sides
// of every interface (GLSL only: the host never sees these).
#ifndef VERSOR_SHARED_VARYINGS_H
#define VERSOR_SHARED_VARYINGS_H

// forward.vert -> forward.frag: the direct tangent-space Phong path (section 2.5.2).
// VERSOR_FORWARD_LIGHT_SLOTS is shared/forward.h's.
#define VERSOR_VARYING_FORWARD_UV 0            // vec4: xy TEXCOORD_0, zw TEXCOORD_1
#define VERSOR_VARYING_FORWARD_VIEW_TANGENT 1  // vec3: towards the eye, tangent space
#define VERSOR_VARYING_FORWARD_WORLD 2         // vec3: world position
#define VERSOR_VARYING_FORWARD_LIGHT_TANGENT 3  // vec3[VERSOR_FORWARD_LIGHT_SLOTS]
#define VERSOR_VARYING_FORWARD_WORLD_TO_TANGENT (3 + VERSOR_FORWARD_LIGHT_SLOTS)  // vec4
#define VERSOR_VARYING_FORWARD_HANDEDNESS (4 + VERSOR_FORWARD_LIGHT_SLOTS)        // float
#define VERSOR_VARYING_FORWARD_COLOR (5 + VERSOR_FORWARD_LIGHT_SLOTS)  // vec4: COLOR_0
#define VERSOR_VARYING_FORWARD_UV23 (6 + VERSOR_FORWARD_LIGHT_SLOTS)   // vec4: TEXCOORD_2, _3

// surface_frame.vert -> forward_many.frag, gbuffer.frag: the frame itself travels.
#define VERSOR_VARYING_FRAME_UV 0                // vec4: xy TEXCOORD_0, zw TEXCOORD_1
#define VERSOR_VARYING_FRAME_WORLD_TO_TANGENT 1  // vec4: normalized per fragment
#define VERSOR_VARYING_FRAME_HANDEDNESS 2        // float
#define VERSOR_VARYING_FRAME_WORLD 3             // vec3
#define VERSOR_VARYING_FRAME_COLOR 4             // vec4: COLOR_0
#define VERSOR_VARYING_FRAME_UV23 5              // vec4: TEXCOORD_2, TEXCOORD_3

// forward_tbn.vert -> forward_tbn.frag, gbuffer_tbn.frag: the reference pipeline's TBN.
#define VERSOR_VARYING_TBN_UV 0       // vec4: xy TEXCOORD_0, zw TEXCOORD_1
#define VERSOR_VARYING_TBN_WORLD 1    // vec3
#define VERSOR_VARYING_TBN_NORMAL 2   // vec3: world space
#define VERSOR_VARYING_TBN_TANGENT 3  // vec4: world space, w bitangent sign
#define VERSOR_VARYING_TBN_COLOR 4    // vec4: COLOR_0
#define VERSOR_VARYING_TBN_UV23 5     // vec4: TEXCOORD_2, TEXCOORD_3

// shadow.vert, shadow_tbn.vert -> shadow.frag: what the alpha test reads.
#define VERSOR_VARYING_SHADOW_UV 0     // vec4: xy TEXCOORD_0, zw TEXCOORD_1
#define VERSOR_VARYING_SHADOW_UV23 1   // vec4: TEXCOORD_2, TEXCOORD_3
#define VERSOR_VARYING_SHADOW_COLOR 2  // vec4: COLOR_0

// surface_bake.vert -> surface_bake.frag.
#define VERSOR_VARYING_BAKE_WORLD 0             // vec3
#define VERSOR_VARYING_BAKE_WORLD_TO_TANGENT 1  // vec4
#define VERSOR_VARYING_BAKE_HANDEDNESS 2        // float

// fur.vert -> fur.frag.
#define VERSOR_VARYING_FUR_WORLD 0    // vec3
#define VERSOR_VARYING_FUR_TANGENT 1  // vec3: along the strand
#define VERSOR_VARYING_FUR_U 2        // float: root 0 to tip 1

// particles.vert -> particles.frag.
#define VERSOR_VARYING_PARTICLE_WORLD 0   // vec3
#define VERSOR_VARYING_PARTICLE_NORMAL 1  // vec3

// background.vert -> background.frag.
#define VERSOR_VARYING_BACKGROUND_NDC 0  // vec2

// points_lines.vert -> points_lines.frag, surface_frames.vert -> surface_frames.frag.
#define VERSOR_VARYING_POINTS_COLOR 0          // vec4
#define VERSOR_VARYING_SURFACE_FRAMES_COLOR 0  // vec3

// panel.vert -> panel.frag.
#define VERSOR_VARYING_PANEL_UV 0     // vec2
#define VERSOR_VARYING_PANEL_COLOR 1  // vec4

#endif
