// Culling on the GPU (cull.comp.glsl): every drawn copy of an opaque instance is a candidate with
// its mesh's bounding sphere; candidates are grouped in batches that share a mesh, a material and
// a pipeline, so that one indirect draw (vkCmdDrawIndexedIndirectCount) draws a batch's copies
// that a view keeps. A kept candidate's command draws one instance whose first instance is its
// node slot (the draws' push constants then name node 0), so that the vertex stage finds its
// spatial at nodes[draw.node_index + gl_InstanceIndex] as in a direct draw. Host code:
// engine/render/resources/draw_batches.cpp, engine/render/passes/culling_pass.cpp; the CPU form of the frustum test
// is engine/scene/view_culling.cpp. The camera culls in two phases against occlusion too: what it
// saw last frame is drawn first (early), the depth pyramid is built from that depth, and the rest
// in view is tested against it (late) and drawn when it may show. A batch of a mesh with levels of
// detail is followed by one batch per coarser level; each kept copy goes to the coarsest level
// whose error, projected to the view, stays under the view's limit.
#ifndef VERSOR_SHARED_CULLING_H
#define VERSOR_SHARED_CULLING_H

#include "camera.h"
#include "prelude.h"
#include "spatial.h"

#define VERSOR_CULL_BINDING_NODES 0       // GpuSpatial[] (the scene's nodes, this frame)
#define VERSOR_CULL_BINDING_CANDIDATES 1  // GpuCullCandidate[]
#define VERSOR_CULL_BINDING_BATCHES 2     // GpuCullBatch[]
#define VERSOR_CULL_BINDING_COMMANDS 3    // uint[]: VkDrawIndexedIndirectCommand, 5 words each
#define VERSOR_CULL_BINDING_COUNTS 4      // uint[]: kept commands per batch
#define VERSOR_CULL_BINDING_VISIBILITY \
  5                                    // uint[]: per candidate, 1 when the camera saw it last frame
#define VERSOR_CULL_BINDING_PYRAMID 6  // sampler2D: the depth pyramid (depth_pyramid.h)
#define VERSOR_CULL_BINDING_CAMERA 7   // the frame's GpuView (its camera, for VERSOR_CULL_CASTERS)

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl). The
// frame's view buffer starts with its camera (shared/view.h).
#define VERSOR_CULL_BINDINGS(X) \
  X(VERSOR_CULL_BINDING_NODES, storage_buffer, compute, readonly, Nodes, GpuSpatial nodes[]) \
  X(VERSOR_CULL_BINDING_CANDIDATES, storage_buffer, compute, readonly, Candidates, GpuCullCandidate candidates[]) \
  X(VERSOR_CULL_BINDING_BATCHES, storage_buffer, compute, readonly, Batches, GpuCullBatch batches[]) \
  X(VERSOR_CULL_BINDING_COMMANDS, storage_buffer, compute, writeonly, Commands, uint commands[]) \
  X(VERSOR_CULL_BINDING_COUNTS, storage_buffer, compute, , Counts, uint counts[]) \
  X(VERSOR_CULL_BINDING_VISIBILITY, storage_buffer, compute, , Visibility, uint visible[]) \
  X(VERSOR_CULL_BINDING_PYRAMID, sampled_image, compute, , sampler2D, pyramid) \
  X(VERSOR_CULL_BINDING_CAMERA, storage_buffer, compute, readonly, CameraBlock, GpuCamera camera)

// What a run of the culling pass does (GpuCullView::occlusion.w).
#define VERSOR_CULL_FRUSTUM 0u  // keep what is in the view
#define VERSOR_CULL_EARLY 1u    // keep what is in the view and was visible last frame
#define VERSOR_CULL_LATE \
  2u  // test what is in the view against the pyramid; note what is
      // visible; keep what is visible and was not kept early
#define VERSOR_CULL_CASTERS \
  4u  // a shadow view: keep what is in the view and whose shadow can fall in the camera's view
#define VERSOR_CULL_FIRST \
  3u  // the camera's first frame (nothing seen before it to occlude with): keep
      // what is in the view and note it as visible, for the next frame's early phase
#define VERSOR_CULL_GROUP 64
#define VERSOR_CULL_COMMAND_WORDS \
  5  // indexCount, instanceCount, firstIndex, vertexOffset, firstInstance

VERSOR_SHARED_BEGIN

struct GpuCullCandidate {
  vec4 sphere;  // the mesh's bounding sphere in its own space: centre, radius (< 0: always kept)
  uvec4 ids;    // x: node slot, y: batch, zw: 0
};
VERSOR_CHECK_LAYOUT(GpuCullCandidate, 32);

#define VERSOR_CULL_NO_LEVEL 0xffffffffu

struct GpuCullBatch {
  // x: index count, y: its first command (in a view's region), z: the most commands it can keep,
  // w: the batch of the next coarser level of detail, or VERSOR_CULL_NO_LEVEL
  uvec4 draw;
  vec4 lod;  // x: this level's error in its mesh's units (0 for the finest), yzw: 0
};
VERSOR_CHECK_LAYOUT(GpuCullBatch, 32);

struct GpuCullView {
  GpuSpatial view_to_world;  // looks down its -z axis
  vec4 projection;           // project_view()'s numbers
  // x: candidates, y: the view's first command (commands before it are other views'),
  // z: the view's first count, w: 0
  uvec4 counts;
  // x, y: the depth target's size in pixels, z: the pyramid's levels, w: VERSOR_CULL_FRUSTUM,
  // _EARLY, _LATE, _FIRST or _CASTERS
  uvec4 occlusion;
  // x: pixels per unit at distance 1 (the projection's y number times half the target's height),
  // y: the largest error in pixels a coarser level may show (0: always the finest), zw: 0
  vec4 lod;
};
VERSOR_CHECK_LAYOUT(GpuCullView, 96);

VERSOR_SHARED_END

#endif
