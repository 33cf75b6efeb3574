// Where an instance's surface can be in the scene's current pose, as world bounds: skinned
// instances from their bones (their vertices are placed by the joints, not by node_to_world),
// morphed ones grown by their targets' weighted offsets. Shadow views take their casters' reach
// from these, so that a character walking away from its bind pose still casts.
#pragma once

#include <vector>

#include "versor/geometry/mesh.h"
#include "versor/scene/scene.h"

namespace versor {

// What a mesh's posed bounds are made from, computed once per mesh.
struct PoseBoundsBasis {
  Bounds rest;  // every vertex, in mesh space
  // Skinned: per joint slot, the vertices it moves (weight > 0); empty (min > max) for a joint
  // that moves none.
  std::vector<Bounds> joints;
  std::vector<Bounds> target_offsets;  // per morph target, its position offsets
};

PoseBoundsBasis pose_bounds_basis(const Mesh& mesh);

// World bounds of `instance` (every copy) in the scene's current pose. Skinned: the union of each
// joint's box moved by its bone, grown by a quarter of the largest joint box's diagonal, since a
// dual-quaternion blend of two bones can leave the boxes by up to r (1 - cos(angle / 2)).
// Precondition: a validated scene; `basis` is pose_bounds_basis of the instance's mesh.
Bounds posed_bounds(const PoseBoundsBasis& basis, const Scene& scene, const Instance& instance);

}  // namespace versor
