// Hemisphere preprocessing (chapter section 2.6, Algorithm 2.2): after it, the three frame
// quaternions of every triangle have pairwise non-negative dot products, so that the quaternion
// interpolated across the triangle and normalized per fragment is the right orientation.
//
// Steps:
//  1. Sign choice. q and -q are one orientation, so each vertex may be negated freely. Negating a
//     vertex flips two of a triangle's three pair signs, so the parity of a triangle's negative
//     pairs cannot change: "odd" triangles (1 or 3 negative pairs) need an edge split whatever the
//     signs, and the goal is to leave every other triangle with none. Signs are propagated along a
//     maximum spanning forest of the vertex graph weighted by |dot| (largest agreements first),
//     then improved by greedy single-vertex flips that reduce the triangles still needing work.
//     Without the sign choice every quaternion is taken with w >= 0.
//  2. Algorithm 2.2 on the rest: N == 2: the common vertex is cloned with its quaternion negated
//     (one clone per vertex, shared by all triangles that need it); N == 3: one vertex is cloned,
//     leaving N == 1.
//  3. N == 1: the negative edge (a, b) is split at its midpoint, whose quaternion is
//     normalize(q_a + q_b): that sum lies in the hemisphere of both ends and of the third vertex,
//     so both halves of the triangle are consistent. Every triangle that shares the edge (welded by
//     position, across UV seams too) is split at the same point, each with a midpoint made from its
//     own two vertices, so no T-junction or crack appears. Each split fixes at least one odd
//     triangle and adds one face per triangle on the edge: at most twice the odd count in all.
// Before step 1, triangles with two corners at one position are removed: they cover no pixels,
// and an edge listed twice by one triangle cannot be split consistently.
#pragma once

#include <array>
#include <cstddef>

#include "versor/geometry/mesh.h"

namespace versor {

// A pair counts as negative when its dot product is below -kHemisphereTolerance. Frames whose
// quaternions are this close to orthogonal are a half turn apart, where either sign interpolates
// equally well; without the margin, float rounding of such pairs would keep re-splitting an edge.
inline constexpr float kHemisphereTolerance = 1e-6f;

struct HemisphereOptions {
  bool choose_signs = true;  // false: every quaternion with w >= 0, as plain Algorithm 2.2
};

struct HemisphereStats {
  size_t vertices_before = 0, vertices_after = 0;
  size_t faces_before = 0, faces_after = 0;
  std::array<size_t, 4> triangles_by_negative_pairs{};  // after the sign choice, index N = 0..3
  size_t odd_triangles = 0;    // N == 1 or 3: the floor of the faces that must be added
  size_t cloned_vertices = 0;  // step 2
  size_t edge_splits = 0;      // step 3, geometric edges
  size_t removed_degenerate_triangles = 0;  // two corners at one point: no area (see below)

  // Faces the edge splits added (faces_after minus the faces kept).
  size_t added_faces() const { return faces_after - (faces_before - removed_degenerate_triangles); }
  size_t mixed_handedness_triangles = 0;  // vertices of both handednesses (reported, not changed)
};

// Makes `mesh` hemisphere-consistent in place (see above); every attribute of new vertices is
// interpolated (append_midpoint). Throws versor::Error naming the mesh if it cannot finish
// (only possible for quaternions that are exactly opposite across an edge).
HemisphereStats make_hemisphere_consistent(Mesh& mesh, const HemisphereOptions& options = {});

// Number of triangles whose quaternions have a negative pairwise dot product (below
// -kHemisphereTolerance); 0 after the preprocessing.
size_t count_inconsistent_triangles(const Mesh& mesh);

// Negative pairs of triangle t, 0..3.
int negative_pairs(const Mesh& mesh, size_t t);

}  // namespace versor
