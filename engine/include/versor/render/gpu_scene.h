// A Scene on the device: its meshes, the node spatials and materials as storage buffers, and the
// per-frame data (camera, light) as a host-visible uniform buffer.
#pragma once

#include <vector>

#include "shared/forward.h"
#include "versor/gpu/buffer.h"
#include "versor/render/gpu_mesh.h"
#include "versor/scene/scene.h"

namespace versor::render {

struct GpuDraw {
  uint32_t mesh;
  shader::GpuDrawConstants constants;
};

class GpuScene {
 public:
  // Validates and uploads the scene. Throws versor::Error naming the scene and the problem.
  GpuScene(gpu::Context& context, const Scene& scene);

  // Writes the camera and lighting for a target of the given aspect ratio (width / height).
  void update_frame(const Scene& scene, float aspect);

  const std::vector<GpuMesh>& meshes() const { return meshes_; }
  const std::vector<GpuDraw>& draws() const { return draws_; }
  const gpu::Buffer& nodes() const { return nodes_; }
  const gpu::Buffer& materials() const { return materials_; }
  const gpu::Buffer& frame() const { return frame_; }

 private:
  std::vector<GpuMesh> meshes_;
  std::vector<GpuDraw> draws_;
  gpu::Buffer nodes_;
  gpu::Buffer materials_;
  gpu::Buffer frame_;
};

// GPU forms of the scene types, shared with tests.
shader::GpuSpatial to_gpu(const Spatial& spatial);
shader::GpuMaterial to_gpu(const Material& material);

}  // namespace versor::render
