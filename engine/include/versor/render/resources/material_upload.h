// The scene's materials as the shaders read them (shared/material.h), and the Phong shading slots
// the deferred G-buffer names in 8 bits.
#pragma once

#include <vector>

#include "shared/material.h"
#include "versor/scene/scene.h"

namespace versor::render {

struct MaterialTable {
  std::vector<shader::GpuMaterial> materials;  // one per Scene::materials, phong.w its slot
  std::vector<vec4> shading_slots;             // distinct (specular strength, Phong exponent) pairs
};

// The GPU form of one material (its shading slot left 0).
shader::GpuMaterial to_gpu(const Material& material);

// Every material of the scene, with distinct Phong pairs numbered in order of first use (slots
// beyond VERSOR_MAX_SHADING_SLOTS are clamped; the deferred path refuses such scenes).
MaterialTable material_table(const Scene& scene);

}  // namespace versor::render
