// A file opened for viewing (a glTF, .glb or .vsr file): its scene read with the hemisphere
// preprocessing, its images decoded, posed at the start of an animation and seen through its
// camera or framed from its bounds, with what the panel reports about it. Used for the file on
// the command line and, on a worker thread, for files dropped on the window or opened by a script.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "versor/scene/scene.h"
#include "viewer_panel.h"

struct ViewingChoices {
  bool hemisphere = true;  // run the hemisphere preprocessing on a glTF file's meshes
  int gltf_scene = -1;     // the file's scene N; -1: its default
  int camera = -1;         // the file's camera N; -1: the default view
  int animation = 0;       // the animation to pose at `time`; -1: the rest pose
  float time = 0.0f;
  std::string variant;     // KHR_materials_variants: the variant's name or index; empty: none
};

struct ViewedFile {
  versor::Scene scene;
  int animation = -1;  // the animation posed (-1: none, or the file has none)
  ModelFacts facts;    // source and hemisphere statistics (the rest is the viewer's to fill)
  std::vector<std::string> warnings;
};

// Reads `file`. `progress(done, total)` reports the primitives processed (from the calling
// thread). Throws versor::Error naming the file and the problem (also for a scene that draws
// nothing, an image that does not decode, an animation or camera it does not have).
ViewedFile open_for_viewing(const std::filesystem::path& file, const ViewingChoices& choices,
                            const std::function<void(size_t, size_t)>& progress = {});

// The panel's counts for `scene`: the vertices and triangles of the meshes it draws (each once).
void count_model(const versor::Scene& scene, ModelFacts& facts);
