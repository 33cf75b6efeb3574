// Bindings and constants of the morph pass (morph.comp.glsl; host code engine/render/passes/morph_pass.cpp
// and gpu_scene.cpp). One dispatch per morphed instance, before skinning (glTF's order); the
// outputs replace the mesh's vertex buffers in that instance's draws, or in its skinning.
#ifndef VERSOR_SHARED_MORPH_H
#define VERSOR_SHARED_MORPH_H

#include "compact_vertex.h"
#include "prelude.h"

#define VERSOR_MORPH_WORKGROUP_SIZE 64

#define VERSOR_MORPH_BINDING_POSITIONS 0  // vec4[]: base position, w handedness
#define VERSOR_MORPH_BINDING_FRAMES 1     // vec4[]: base frame quaternion
#define VERSOR_MORPH_BINDING_NORMALS 2    // vec4[]: base reference NORMAL
#define VERSOR_MORPH_BINDING_TANGENTS 3   // vec4[]: base reference TANGENT, w handedness
// vec4[3 per target and vertex]: POSITION, NORMAL, TANGENT deltas of target k, vertex v at
// 3 * (k * vertex_count + v) (zeros where the target leaves the attribute alone).
#define VERSOR_MORPH_BINDING_DELTAS 4
#define VERSOR_MORPH_BINDING_WEIGHTS 5        // float[]: this frame's weight of each target
#define VERSOR_MORPH_BINDING_OUT_POSITIONS 6  // vec4[]: morphed position, w handedness
#define VERSOR_MORPH_BINDING_OUT_FRAMES 7     // vec4[]: morphed frame quaternion
#define VERSOR_MORPH_BINDING_OUT_NORMALS 8    // vec4[]: morphed reference NORMAL
#define VERSOR_MORPH_BINDING_OUT_TANGENTS 9   // vec4[]: morphed reference TANGENT
#define VERSOR_MORPH_BINDING_COMPACT 10       // uvec4[]: compact base vertices
#define VERSOR_MORPH_BINDING_COMPACT_RANGES 11  // GpuCompactRanges (storage)

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_MORPH_BINDINGS(X) \
  X(VERSOR_MORPH_BINDING_POSITIONS, storage_buffer, compute, readonly, Positions, vec4 positions[]) \
  X(VERSOR_MORPH_BINDING_FRAMES, storage_buffer, compute, readonly, Frames, vec4 frames[]) \
  X(VERSOR_MORPH_BINDING_NORMALS, storage_buffer, compute, readonly, Normals, vec4 normals[]) \
  X(VERSOR_MORPH_BINDING_TANGENTS, storage_buffer, compute, readonly, Tangents, vec4 tangents[]) \
  X(VERSOR_MORPH_BINDING_DELTAS, storage_buffer, compute, readonly, Deltas, vec4 deltas[]) \
  X(VERSOR_MORPH_BINDING_WEIGHTS, storage_buffer, compute, readonly, Weights, float weights[]) \
  X(VERSOR_MORPH_BINDING_OUT_POSITIONS, storage_buffer, compute, writeonly, OutPositions, vec4 out_positions[]) \
  X(VERSOR_MORPH_BINDING_OUT_FRAMES, storage_buffer, compute, writeonly, OutFrames, vec4 out_frames[]) \
  X(VERSOR_MORPH_BINDING_OUT_NORMALS, storage_buffer, compute, writeonly, OutNormals, vec4 out_normals[]) \
  X(VERSOR_MORPH_BINDING_OUT_TANGENTS, storage_buffer, compute, writeonly, OutTangents, vec4 out_tangents[]) \
  VERSOR_COMPACT_VERTEX_BINDINGS(X, VERSOR_MORPH_BINDING_COMPACT, VERSOR_MORPH_BINDING_COMPACT_RANGES, compute)

// GpuMorphConstants.inputs bits. The base position and frame come from the compact stream where
// the mesh has one (else from the float streams); the reference NORMAL/TANGENT are morphed only
// once the reference pipeline has uploaded them (GpuScene::prepare).
#define VERSOR_MORPH_COMPACT_BASE 1u
#define VERSOR_MORPH_REFERENCE 2u

VERSOR_SHARED_BEGIN

struct GpuMorphConstants {
  uint vertex_count;
  uint target_count;
  uint inputs;  // VERSOR_MORPH_* bits
  uint reserved;
};
VERSOR_CHECK_LAYOUT(GpuMorphConstants, 16);

VERSOR_SHARED_END

#endif
