// A mesh's bounding sphere for culling: centred on its bounding box, as large as its farthest
// vertex from there. Not the smallest sphere, but close to it for the boxes of ordinary models
// and cheap to make; every vertex is inside it.
#pragma once

#include "versor/geometry/mesh.h"
#include "versor/math/sphere.h"

namespace versor {

// Precondition: the mesh has at least one vertex (validate_mesh holds).
Sphere bounding_sphere(const Mesh& mesh);

}  // namespace versor
