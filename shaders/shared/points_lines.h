// Bindings and push constants of the points-and-lines pass (points_lines.vert.glsl /
// points_lines.frag.glsl; host code engine/render/passes/points_lines_pass.cpp): glTF POINTS and LINES
// primitives drawn unlit in their material's base colour times COLOR_0.
#ifndef VERSOR_SHARED_POINTS_LINES_H
#define VERSOR_SHARED_POINTS_LINES_H

#include "prelude.h"
#include "view.h"

#define VERSOR_POINTS_BINDING_VIEW 0       // GpuView (uniform)
#define VERSOR_POINTS_BINDING_MATERIALS 1  // GpuMaterial[]
#define VERSOR_POINTS_BINDING_POSITIONS 2  // vec4[]: position xyz
#define VERSOR_POINTS_BINDING_COLORS 3     // vec4[]: COLOR_0, linear RGBA (white when absent)
#define VERSOR_POINTS_BINDING_NODES 4      // GpuSpatial[]: as the mesh draws' nodes

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_POINTS_BINDINGS(X) \
  VERSOR_VIEW_BINDING(X, VERSOR_POINTS_BINDING_VIEW, vertex_fragment) \
  X(VERSOR_POINTS_BINDING_MATERIALS, storage_buffer, vertex_fragment, readonly, Materials, GpuMaterial materials[]) \
  X(VERSOR_POINTS_BINDING_POSITIONS, storage_buffer, vertex_fragment, readonly, Positions, vec4 positions[]) \
  X(VERSOR_POINTS_BINDING_COLORS, storage_buffer, vertex_fragment, readonly, Colors, vec4 colors[]) \
  X(VERSOR_POINTS_BINDING_NODES, storage_buffer, vertex_fragment, readonly, Nodes, GpuSpatial nodes[])

VERSOR_SHARED_BEGIN

struct GpuPointsConstants {
  uint node_index;  // the first copy's entry in the nodes buffer; gl_InstanceIndex adds
  uint material_index;
  float point_size;  // pixels
  uint reserved;
};
VERSOR_CHECK_LAYOUT(GpuPointsConstants, 16);

VERSOR_SHARED_END

#endif
