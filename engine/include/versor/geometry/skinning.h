// CPU skinning: the reference the GPU compute skinning is tested against, and the baseline of the
// skinning benchmark. Each vertex has up to eight influences (JOINTS_0/WEIGHTS_0 and, where
// present, JOINTS_1/WEIGHTS_1); weights are divided by their sum, and a vertex whose weights sum
// to zero stays in its bind pose. Bones are bind-pose-world to posed-world transforms.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "versor/geometry/mesh.h"
#include "versor/math/spatial.h"

namespace versor {

// Dual-quaternion skinning: the bones' rigid parts, each taken with w >= 0 (bones move from the
// bind pose; this keeps the skinned frames of neighbouring vertices in one 4D hemisphere), blended
// as dual quaternions with the antipodality fix (versor::blend), their uniform scales blended
// linearly and applied to the bind-pose position first. frames[v] takes world vectors into the
// skinned tangent space (the bind frame times the inverse blended rotation); the handedness is the
// bind pose's.
struct DualQuatSkinned {
  std::vector<vec3> positions;
  std::vector<TangentFrame> tangent_frames;
};
// Precondition: mesh.skinned() and every joint index < bones.size().
DualQuatSkinned skin_dual_quaternion(const Mesh& mesh, std::span<const Spatial> bones);

// Linear blend skinning with matrices (the reference pipeline's): the weighted sum of the bone
// matrices applied to the position, its inverse transpose to the NORMAL, itself to the TANGENT.
struct LinearSkinned {
  std::vector<vec3> positions;
  std::vector<vec3> normals;   // unit
  std::vector<vec4> tangents;  // xyz unit, w the bind pose's handedness
};
// Precondition as above; bones as 4x4 matrices (for example versor::to_mat4 of the spatials).
LinearSkinned skin_linear(const Mesh& mesh, std::span<const glm::mat4> bones);

}  // namespace versor
