// The scene's textures on the device: its images decoded (when still encoded) and uploaded once
// per colour space a material reads them in, its samplers as glTF maps them, and per material
// the view and sampler of each texture it samples, with defaults where it has none (white; a
// flat normal; white occlusion and metallic-roughness; white emissive, scaled by the factor), in
// a descriptor set per material (set VERSOR_MATERIAL_SET of every draw layout).
#pragma once

#include <vector>

#include "shared/material.h"
#include "versor/gpu/descriptor_sets.h"
#include "versor/gpu/image.h"
#include "versor/gpu/texture.h"
#include "versor/scene/scene.h"

namespace versor::render {

// A glTF sampler as Vulkan's: filters, mip mode and wrap modes.
gpu::SamplerDesc sampler_desc(const Sampler& sampler);

// A texture for a binding that reads nothing of use (white, 1 x 1), with its sampler.
struct TextureStandIn {
  VkImageView view;
  VkSampler sampler;
};

class SceneTextures {
 public:
  // Throws versor::Error naming the scene and image when an image does not decode.
  SceneTextures(gpu::Context& context, const Scene& scene);

  // Material `index`'s textures, each at binding VERSOR_TEXTURE_*. Precondition: index is a
  // material of the scene.
  VkDescriptorSet material_set(uint32_t index) const { return material_sets_[index]; }
  size_t image_count() const { return images_.size(); }
  TextureStandIn stand_in() const { return {images_[0].view(), samplers_.back().handle()}; }

 private:
  std::vector<gpu::Image> images_;      // the defaults, then the scene's
  std::vector<gpu::Sampler> samplers_;  // the scene's, then the default one
  gpu::DescriptorSets material_sets_;
};

}  // namespace versor::render
