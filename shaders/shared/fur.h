// Fur grown from a baked surface (fur_step.comp.glsl, fur.vert/frag.glsl, fur_shadow.vert.glsl):
// the strand and point layouts, the per-step and per-draw constants and the bindings. Host code:
// engine/render/effects/surface_fur.cpp, engine/render/effects/fur_pass.cpp; the CPU twin:
// engine/scene/fur_simulation.cpp.
#ifndef VERSOR_SHARED_FUR_H
#define VERSOR_SHARED_FUR_H

#include "prelude.h"
#include "surface_bake.h"

// Bindings 0-3 are the surface sampling tables and bake (VERSOR_SURFACE_SAMPLING_BINDING_*).
#define VERSOR_FUR_BINDING_STRANDS 5  // GpuStrand[strands]
#define VERSOR_FUR_BINDING_POINTS 6   // GpuStrandPoint[strands * (segments + 1)], root first

// The simulation step's binding list (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_FUR_STEP_BINDINGS(X) \
  VERSOR_SURFACE_SAMPLING_INPUT_BINDINGS(X) \
  X(VERSOR_FUR_BINDING_STRANDS, storage_buffer, compute, readonly, Strands, GpuStrand strands[]) \
  X(VERSOR_FUR_BINDING_POINTS, storage_buffer, compute, , Points, GpuStrandPoint points[])
#define VERSOR_FUR_GROUP 64
// Drawing: the strands' points and the frame's view; the shadow atlas and views at
// VERSOR_SHADOW_BINDING_* (fur.frag looks its shadows up, fur_shadow.vert casts into the views).
#define VERSOR_FUR_DRAW_BINDING_POINTS 0
#define VERSOR_FUR_DRAW_BINDING_VIEW 1

// The draws' binding list (versor/gpu/binding_list.h).
#define VERSOR_FUR_DRAW_BINDINGS(X) \
  X(VERSOR_FUR_DRAW_BINDING_POINTS, storage_buffer, vertex, readonly, Points, GpuStrandPoint points[]) \
  VERSOR_VIEW_BINDING(X, VERSOR_FUR_DRAW_BINDING_VIEW, vertex_fragment) \
  VERSOR_SHADOW_LOOKUP_BINDINGS(X, fragment, vertex_fragment)

// A step either grows every strand into its rest shape (the first) or moves it.
#define VERSOR_FUR_GROW 0u
#define VERSOR_FUR_MOVE 1u

// The random draws of one strand, by draw number (random_bits(seed, strand, draw)).
#define VERSOR_FUR_DRAW_TEXEL 0u
#define VERSOR_FUR_DRAW_LENGTH 1u
#define VERSOR_FUR_DRAW_CURL_PHASE 2u

VERSOR_SHARED_BEGIN

// What a strand keeps from its growth: where it grows and how it is shaped.
struct GpuStrand {
  uvec4 root;  // x: the baked texel (row-major index), y: the strand whose tip it clumps to, zw: 0
  vec4 shape;  // x: length, y: curl phase (radians), z: one segment's length, w: unused
};
VERSOR_CHECK_LAYOUT(GpuStrand, 32);

struct GpuStrandPoint {
  vec4 position;  // world xyz; w: 0
  vec4 previous;  // the position one step before (Verlet); w: 0
};
VERSOR_CHECK_LAYOUT(GpuStrandPoint, 32);

struct GpuFurStep {
  uvec4 counts;  // x: strands, y: segments per strand, z: VERSOR_FUR_GROW or _MOVE, w: the bake's
                 // width
  vec4
      shape;  // x: curl radius (share of the length), y: curl turns, z: lean (radians), w: clumping
  vec4 forces;  // xyz: gravity (world units per second squared), w: damping (per second)
  vec4 step;  // x: time step (seconds), y: stiffness (share of the way to the rest shape per step),
              // zw: 0
};
VERSOR_CHECK_LAYOUT(GpuFurStep, 64);

struct GpuFurDraw {
  vec4 root_color;  // linear RGB at the root; a: the ribbon's width at the root (world units)
  vec4 tip_color;   // linear RGB at the tip; a: Kajiya-Kay specular exponent
  uvec4 counts;     // x: strands, y: segments per strand, z: shadow view (fur_shadow.vert), w: 0
  vec4 shading;     // x: specular strength, y: the tip's width as a share of the root's, zw: 0
};
VERSOR_CHECK_LAYOUT(GpuFurDraw, 64);

VERSOR_SHARED_END

#endif
