// Which bounding spheres a view can see: the CPU form of the culling pass's frustum test
// (shaders/cull.comp.glsl), used to check the GPU's choices and to count. A view is a spatial
// (view to world, looking down -z) and project_view's four numbers, as every camera and shadow
// view in Versor is.
#pragma once

#include <cstddef>

#include "versor/math/spatial.h"
#include "versor/math/sphere.h"
#include "versor/scene/scene.h"

namespace versor {

// False only when the sphere lies wholly outside one of the view's planes: left, right, bottom,
// top and near (a perspective view has no far plane; an orthographic one has one). Conservative:
// a sphere that touches the view volume is in it.
bool sphere_in_view(const Spatial& view_to_world, const vec4& projection, const Sphere& world);

// Whether a shadow caster (a sphere) in the shadow view (view_to_world, projection) can shadow
// anything the camera sees: the sphere swept away from the light (along the view's axis for an
// orthographic view, a directional light's; away from the view's position for a perspective
// one) is not wholly outside one of the camera's planes while moving no closer to its inside.
// Conservative, as sphere_in_view is.
bool shadow_reaches_view(const Spatial& view_to_world, const vec4& projection,
                         const Spatial& camera_to_world, const vec4& camera_projection,
                         const Sphere& caster);

// The drawn copies of the scene's opaque instances whose bounding spheres the scene's camera can
// see at `aspect` (skinned and morphed instances count as seen: their vertices move away from the
// mesh's sphere). What the culling pass keeps.
size_t count_in_view(const Scene& scene, float aspect);

}  // namespace versor
