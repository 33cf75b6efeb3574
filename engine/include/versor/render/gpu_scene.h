// A Scene on the device: meshes, textures and samplers, the node spatials and materials as
// storage buffers, and the per-frame data (camera, lights) as a host-visible uniform buffer.
#pragma once

#include <map>
#include <memory>
#include <vector>

#include "shared/forward.h"
#include "shared/forward_tbn.h"
#include "versor/gpu/buffer.h"
#include "versor/gpu/texture.h"
#include "versor/render/gpu_mesh.h"
#include "versor/scene/scene.h"

namespace versor::render {

struct GpuDraw {
  uint32_t mesh;
  shader::GpuDrawConstants constants;
  bool double_sided;
};

// The textures a material samples, with their samplers; defaults (white, flat normal) where the
// material has none.
struct GpuMaterialTextures {
  VkImageView base_color;
  VkSampler base_color_sampler;
  VkImageView normal;
  VkSampler normal_sampler;
};

class GpuScene {
 public:
  // Validates and uploads the scene, decoding images that are still encoded. Throws
  // versor::Error naming the scene and the problem.
  GpuScene(gpu::Context& context, const Scene& scene);

  // Writes the camera and lighting for a target of the given aspect ratio (width / height).
  // The scene's punctual lights are used when it has any (the first VERSOR_FORWARD_MAX_LIGHTS),
  // otherwise its default directional light.
  void update_frame(const Scene& scene, float aspect);

  const std::vector<GpuMesh>& meshes() const { return meshes_; }
  const std::vector<GpuDraw>& draws() const { return draws_; }
  const std::vector<GpuMaterialTextures>& material_textures() const { return material_textures_; }
  const gpu::Buffer& nodes() const { return nodes_; }
  const gpu::Buffer& materials() const { return materials_; }
  const gpu::Buffer& frame() const { return frame_; }
  // The reference pipeline's node matrices and frame data (made with GLM, see forward_tbn.h).
  const gpu::Buffer& node_matrices() const { return node_matrices_; }
  const gpu::Buffer& tbn_frame() const { return tbn_frame_; }
  // Lights beyond what the forward pass takes, left out of the last update_frame.
  size_t lights_left_out() const { return lights_left_out_; }
  // Lights the last update_frame wrote (1 to VERSOR_FORWARD_MAX_LIGHTS).
  uint32_t light_count() const { return light_count_; }

 private:
  std::vector<GpuMesh> meshes_;
  std::vector<GpuDraw> draws_;
  std::vector<gpu::Image> images_;
  std::vector<gpu::Sampler> samplers_;  // the scene's, then the default one
  std::vector<GpuMaterialTextures> material_textures_;
  gpu::Buffer nodes_;
  gpu::Buffer materials_;
  gpu::Buffer frame_;
  gpu::Buffer node_matrices_;
  gpu::Buffer tbn_frame_;
  size_t lights_left_out_ = 0;
  uint32_t light_count_ = 0;
};

// GPU forms of the scene types, shared with tests.
shader::GpuSpatial to_gpu(const Spatial& spatial);
shader::GpuMaterial to_gpu(const Material& material);
shader::GpuLight to_gpu(const PunctualLight& light);

}  // namespace versor::render
