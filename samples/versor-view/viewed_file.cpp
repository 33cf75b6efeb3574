#include "viewed_file.h"

#include <set>

#include "versor/error.h"
#include "versor/scene/animation.h"
#include "versor/scene/framing.h"
#include "versor/scene/material_variants.h"
#include "versor/scene/scene_file.h"

ViewedFile open_for_viewing(const std::filesystem::path& file, const ViewingChoices& choices,
                            const std::function<void(size_t, size_t)>& progress) {
  ViewedFile out;
  versor::ImportOptions import_options;
  import_options.decode_images = false;  // decoded below, once
  import_options.hemisphere = choices.hemisphere;
  import_options.gltf_scene = choices.gltf_scene;
  if (progress) import_options.progress = progress;
  versor::ImportReport report;
  out.scene = versor::load_scene_file(file, import_options, &report);
  out.facts.source = file.string();
  for (const versor::PrimitiveReport& p : report.primitives) {
    out.facts.hemisphere_known = true;
    out.facts.cloned_vertices += p.hemisphere.cloned_vertices;
    out.facts.edge_splits += p.hemisphere.edge_splits;
    out.facts.odd_triangles += p.hemisphere.odd_triangles;
  }
  out.warnings = report.warnings;
  versor::Scene& scene = out.scene;
  if (scene.instances.empty() && scene.points_and_lines.empty())
    throw versor::Error(file.string() + ": the scene draws nothing");
  if (!choices.variant.empty()) {
    try {
      versor::select_variant(scene, versor::find_variant(scene, choices.variant));
    } catch (const versor::Error& e) {
      throw versor::Error(file.string() + ": " + e.what());
    }
  }
  // Decoded here rather than on upload, so that an image that does not decode is reported with
  // the file it is in.
  for (versor::ImageData& image : scene.images) {
    try {
      if (image.rgba.empty()) versor::decode(image);
    } catch (const versor::Error& e) {
      throw versor::Error(file.string() + ": " + e.what());
    }
  }
  if (choices.animation >= 0 && !scene.animations.empty()) {
    if (size_t(choices.animation) >= scene.animations.size())
      throw versor::Error(file.string() + " has " + std::to_string(scene.animations.size()) +
                          " animation(s); there is no animation " +
                          std::to_string(choices.animation));
    out.animation = choices.animation;
    versor::pose_scene(scene, size_t(out.animation), choices.time);
  }
  if (choices.camera >= 0)
    versor::use_scene_camera(scene, size_t(choices.camera));
  else
    versor::use_default_view(scene);
  return out;
}

void count_model(const versor::Scene& scene, ModelFacts& facts) {
  std::set<uint32_t> drawn;
  for (const versor::Instance& instance : scene.instances) drawn.insert(instance.mesh);
  facts.vertices = facts.triangles = 0;
  for (const uint32_t m : drawn) {
    facts.vertices += scene.meshes[m].vertex_count();
    facts.triangles += scene.meshes[m].triangle_count();
  }
}
