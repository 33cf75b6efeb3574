// The GPU half of `versor-bench table` (bench_transforms.comp.glsl): the cost of combining and of
// applying transforms, spatials against 4x4 matrices, timed on the device.
#ifndef VERSOR_SHARED_BENCH_TRANSFORMS_H
#define VERSOR_SHARED_BENCH_TRANSFORMS_H

#include "prelude.h"
#include "spatial.h"

#define VERSOR_BENCH_BINDING_SPATIALS 0  // GpuSpatial[2 per invocation]
#define VERSOR_BENCH_BINDING_MATRICES 1  // mat4[2 per invocation]
#define VERSOR_BENCH_BINDING_OUTPUT 2    // vec4[1 per invocation]: keeps the work observable

// The binding list of descriptor set 0 (versor/gpu/binding_list.h, shaders/bindings.glsl).
#define VERSOR_BENCH_BINDINGS(X) \
  X(VERSOR_BENCH_BINDING_SPATIALS, storage_buffer, compute, readonly, Spatials, GpuSpatial spatials[]) \
  X(VERSOR_BENCH_BINDING_MATRICES, storage_buffer, compute, readonly, Matrices, mat4 matrices[]) \
  X(VERSOR_BENCH_BINDING_OUTPUT, storage_buffer, compute, writeonly, Output, vec4 outputs[])
#define VERSOR_BENCH_WORKGROUP_SIZE 64

// GpuBenchConstants.mode values.
#define VERSOR_BENCH_COMBINE_SPATIALS 0
#define VERSOR_BENCH_COMBINE_MATRICES 1
#define VERSOR_BENCH_APPLY_SPATIAL 2
#define VERSOR_BENCH_APPLY_MATRIX 3

VERSOR_SHARED_BEGIN

struct GpuBenchConstants {
  uint mode;
  uint iterations;  // dependent operations per invocation
  uint count;       // invocations
  uint reserved;
};
VERSOR_CHECK_LAYOUT(GpuBenchConstants, 16);

VERSOR_SHARED_END

#endif
