// Connectivity of a mesh welded by position: vertices at bit-identical positions (UV seams,
// handedness splits, the clones of the hemisphere preprocessing) count as one point. Used to
// check that processing creates no cracks.
#pragma once

#include <cstdint>
#include <vector>

#include "versor/geometry/mesh.h"

namespace versor {

// For each vertex, the id of its welded position (ids are dense, from 0).
std::vector<uint32_t> weld_by_position(const Mesh& mesh);

struct WeldedEdge {
  uint32_t a, b;  // welded position ids, a < b
  bool operator==(const WeldedEdge&) const = default;
};

// Edges used by exactly one triangle of the welded mesh; triangles with two corners at one
// point (which cover nothing) are left out.
std::vector<WeldedEdge> boundary_edges(const Mesh& mesh, const std::vector<uint32_t>& weld);

// True when every boundary edge of `after` lies on a boundary edge of `before` (as a segment, to
// allow boundary edges that were split in the middle) and the two boundaries have the same total
// length: no crack opened, no boundary closed. Relative tolerance 1e-5 of the mesh size.
bool same_boundary(const Mesh& before, const Mesh& after);

}  // namespace versor
