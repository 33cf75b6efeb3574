// Surface baking, as in the chapter: a mesh rasterized in its UV space (TEXCOORD_0, the square
// [0, 1]^2) into two float textures, its world-space position with the handedness and its
// world-to-tangent quaternion, so that later passes can place things on the surface from a texture
// lookup alone (see SurfaceFramesPass). shaders/surface_bake.*.glsl, shaders/shared/surface_bake.h.
#pragma once

#include <vulkan/vulkan.h>

#include <vector>

#include "versor/gpu/image.h"
#include "versor/gpu/lazy_pipeline.h"
#include "versor/gpu/shader.h"
#include "versor/render/resources/gpu_scene.h"

namespace versor::render {

// A rectangle of UV space: (u, v) from `min` to `max`.
struct UvRect {
  vec2 min{0.0f, 0.0f};
  vec2 max{1.0f, 1.0f};
};

// The smallest UvRect holding every TEXCOORD_0 of `mesh` (the unit square when it has none).
UvRect uv_bounds(const Mesh& mesh);

struct BakedSurface {
  // In SHADER_READ_ONLY_OPTIMAL once baked. position (R32G32B32A32_SFLOAT): world xyz and the
  // handedness in w (+1 / -1; 0 where no triangle covers the texel); orientation (the same
  // format): the unit world-to-tangent quaternion (x, y, z, w); area (R32_SFLOAT): the world
  // area the texel covers on its triangle (0 where none does).
  gpu::Image position;
  gpu::Image orientation;
  gpu::Image area;
  VkExtent2D extent{0, 0};
  UvRect uv;  // the UV rectangle the textures cover
};

// The baked texels on the CPU, row by row from v = 0.
struct BakedTexels {
  std::vector<vec4> position;
  std::vector<vec4> orientation;
  std::vector<float> area;
  VkExtent2D extent{0, 0};
};

class SurfaceBaker {
 public:
  static constexpr VkFormat kFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
  static constexpr VkFormat kAreaFormat = VK_FORMAT_R32_SFLOAT;

  // Throws versor::Error when a shader is missing or the pipeline cannot be created.
  explicit SurfaceBaker(gpu::Context& context);

  // Bakes `scene`'s instance `instance` (its mesh, placed by its node) into textures of `extent`
  // covering the UV rectangle `uv`, and waits for the GPU. Where UV islands overlap (mirrored or
  // tiled UVs), the triangle drawn last wins; texture coordinates outside `uv` fall outside the
  // textures. Throws versor::Error for an instance out of range, an empty rectangle or a size the
  // device cannot make.
  BakedSurface bake(const GpuScene& scene, uint32_t instance, VkExtent2D extent,
                    UvRect uv = {}) const;

  // Records a bake of instance `instance` into `target`'s images again (of the size and UV
  // rectangle it was made with), from what the instance's draws read now: for a skinned or
  // morphed instance, the skinning and morph passes' outputs, so that after those passes the
  // bake is of the current pose. The images end in SHADER_READ_ONLY_OPTIMAL, their writes
  // visible to fragment and compute reads. Precondition: `target` came from bake() on this
  // scene's instance; no earlier work still reads it without a barrier this recording makes.
  void record(VkCommandBuffer cmd, const GpuScene& scene, uint32_t instance,
              const BakedSurface& target) const;

  // Copies a bake back to the CPU (waits for the GPU).
  BakedTexels read_back(const BakedSurface& baked) const;

 private:
  gpu::Context& context_;
  gpu::ShaderModule vertex_, fragment_;
  gpu::PipelineLayout layout_;
  gpu::LazyPipeline pipeline_;
};

}  // namespace versor::render
