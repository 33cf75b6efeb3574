// Levels of detail for a scene's meshes: each drawn rigid mesh's chain (geometry/lod_chain.h)
// added to the scene as meshes of its own, listed in Scene::levels_of_detail, for the culling
// pass to choose from per copy by projected error (docs/culling.md). versor-convert --lods stores
// them in .vsr; versor-view --lods makes them at load.
#pragma once

#include <cstddef>

#include "versor/geometry/lod_chain.h"
#include "versor/scene/scene.h"

namespace versor {

struct LevelsOfDetailReport {
  size_t meshes = 0;           // meshes that got coarser levels
  size_t levels = 0;           // coarser levels added, in all
  size_t triangles = 0;        // triangles of the meshes that got levels (level 0)
  size_t level_triangles = 0;  // triangles of the levels added
  HemisphereStats hemisphere;  // the levels' hemisphere preprocessing, summed
};

// Adds the chain of every mesh an instance draws that is neither skinned nor morphed nor has
// levels already; the levels are named "<mesh> lod K". Throws versor::Error naming the mesh when
// the simplifier fails on it.
LevelsOfDetailReport add_levels_of_detail(Scene& scene, const LodOptions& options = {});

}  // namespace versor
