// glTF 2.0 import (.gltf with external or embedded buffers, .glb) into a Scene.
//
// What is read (docs/gltf-files.md, docs/materials.md): triangle primitives (indexed or not;
// strips and fans turned into lists) and points and lines (Scene::points_and_lines); POSITION,
// NORMAL, TANGENT, TEXCOORD_0 to _3, COLOR_0, JOINTS_0/1, WEIGHTS_0/1, morph targets; sparse,
// quantized (KHR_mesh_quantization), meshopt- and Draco-compressed data; materials, textures,
// samplers and images; the node hierarchy as spatials, GPU-instanced copies
// (EXT_mesh_gpu_instancing); perspective and orthographic cameras; KHR_lights_punctual; one of
// the file's scenes (ImportOptions::gltf_scene). Frames follow vertex_streams.h; meshes then go
// through the hemisphere preprocessing.
//
// Transforms a spatial cannot hold: a node whose world transform has non-uniform scale or shear
// is reported with the size of the error. With UnrepresentableTransform::approximate it gets the
// nearest spatial: the rotation of the polar decomposition and the geometric mean of the three
// axis scales (the scale that keeps the volume); with ::refuse the import fails. A mirroring
// transform (negative determinant) is represented exactly: the node draws a copy of its meshes
// reflected in x (mirrored_x: handedness flipped, winding reversed) under a proper spatial.
//
// Safety: every accessor, buffer view and index is bounds-checked; URIs that leave the asset's
// own folder are refused; extensions the file requires and Versor lacks are refused.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "versor/geometry/hemisphere.h"
#include "versor/geometry/vertex_streams.h"
#include "versor/scene/scene.h"

namespace versor {

enum class UnrepresentableTransform { approximate, refuse };

struct ImportOptions {
  UnrepresentableTransform unrepresentable = UnrepresentableTransform::approximate;
  bool decode_images = true;  // false: images keep their names only (conversion needs no pixels)
  bool hemisphere = true;     // run make_hemisphere_consistent on every mesh
  bool choose_signs = true;   // HemisphereOptions::choose_signs
  // Which of the file's scenes to import: -1, the file's `scene`, else its first; a file without
  // scenes has its root nodes imported whatever this says (then only -1 and 0 are accepted).
  int gltf_scene = -1;
  // Called after each primitive with (done, total), for progress display.
  std::function<void(size_t, size_t)> progress;
};

struct TransformIssue {
  std::string node;
  float scale_deviation = 0.0f;  // max over axes of |axis scale / uniform scale - 1|
  float shear = 0.0f;            // max |cos| of the angle between two axes
  bool approximated = false;
};

struct PrimitiveReport {
  std::string name;                      // "mesh 'Helmet' primitive 2"
  size_t vertices_in = 0, faces_in = 0;  // as the file has them
  TangentFrameReport tangent_frames;
  HemisphereStats hemisphere;  // zero when the preprocessing was off
};

struct ImportReport {
  std::vector<std::string> warnings;
  std::vector<TransformIssue> transforms;
  std::vector<PrimitiveReport> primitives;  // in file order: mesh by mesh, primitive by primitive
  size_t mirrored_nodes = 0;
};

// Throws versor::Error whose message starts with the file's path and names the problem.
Scene import_gltf(const std::filesystem::path& file, const ImportOptions& options = {},
                  ImportReport* report = nullptr);

}  // namespace versor
