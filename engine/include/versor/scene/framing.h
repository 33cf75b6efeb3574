// Placing the view camera: the scene's own camera when it has one, otherwise a camera that frames
// everything the scene draws.
#pragma once

#include "versor/geometry/mesh.h"
#include "versor/scene/scene.h"

namespace versor {

// World-space bounds of every instance (each mesh's box corners through its spatial; a skinned
// mesh skinned on the CPU in the scene's current pose).
// Precondition: the scene has instances.
Bounds world_bounds(const Scene& scene);

// Points scene.camera at the centre of world_bounds from the front and a little above (+z, +y),
// far enough that the bounding sphere fits the vertical field of view, with a near plane scaled
// to the scene's size.
void fit_camera_to_scene(Scene& scene);

// The default view of a loaded scene: its first camera when it has one, otherwise fit_camera_to_scene.
void use_default_view(Scene& scene);

// Makes scene.cameras[index] the view camera. Throws versor::Error naming the scene and the
// number of cameras when there is no such camera.
void use_scene_camera(Scene& scene, size_t index);

}  // namespace versor
