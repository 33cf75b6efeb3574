// Levels of detail for a mesh: each level about half the triangles of the one before, made by
// meshoptimizer's simplifier (meshopt_simplify, edge collapses onto existing vertices, attribute
// seams kept) from level 0, then given its own vertices and made hemisphere-consistent again
// (hemisphere.h): a collapse joins vertices that shared no triangle before, whose quaternions may
// lie in opposite 4D hemispheres, so every level needs the preprocessing of its own.
#pragma once

#include <vector>

#include "versor/geometry/hemisphere.h"
#include "versor/geometry/mesh.h"

namespace versor {

struct LodLevel {
  Mesh mesh;        // level 0: the mesh as given
  float error = 0;  // the simplifier's error estimate, in the mesh's units (0 for level 0)
  HemisphereStats hemisphere;
};

struct LodOptions {
  size_t max_levels = 4;      // level 0 included
  float reduction = 0.5f;     // each level's target share of the triangles before it
  float max_error = 0.05f;    // no level beyond this error, as a share of the mesh's extent
  size_t min_triangles = 16;  // no level below this
};

// The chain for `mesh` (hemisphere-consistent already, as imported meshes are): level 0 and then
// each simplified level, stopping at options.max_levels, when a level would remove under a tenth
// of the triangles before it (the simplifier is stuck at seams or borders), or when it would
// exceed max_error. Skinned and morphed meshes get level 0 only (their targets and influences are
// not simplified).
std::vector<LodLevel> build_lod_chain(const Mesh& mesh, const LodOptions& options = {});

}  // namespace versor
