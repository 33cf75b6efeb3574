#include "versor/render/resources/scene_textures.h"

#include <map>

#include "versor/gpu/binding_list.h"

namespace versor::render {

namespace {

VkSamplerAddressMode address_mode(Wrap wrap) {
  switch (wrap) {
    case Wrap::clamp_to_edge:
      return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case Wrap::mirrored_repeat:
      return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    default:
      return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}

// The colour space each texture slot is read in (glTF: colours sRGB, data linear).
constexpr bool kSrgb[VERSOR_TEXTURE_COUNT] = {true,  false, false, false, true,  false, false, true,
                                              false, false, false, true,  false, false, false,
                                              false, false};

}  // namespace

gpu::SamplerDesc sampler_desc(const Sampler& s) {
  gpu::SamplerDesc d;
  d.mag = s.mag == Filter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  d.min = s.min == Filter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
  d.mip = s.mip == Filter::nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST : VK_SAMPLER_MIPMAP_MODE_LINEAR;
  d.mipmaps = s.mipmaps;
  d.wrap_u = address_mode(s.wrap_u);
  d.wrap_v = address_mode(s.wrap_v);
  return d;
}

SceneTextures::SceneTextures(gpu::Context& context, const Scene& scene)
    : material_sets_(context, VERSOR_GPU_BINDINGS(VERSOR_MATERIAL_TEXTURE_BINDINGS),
                     uint32_t(scene.materials.size()), "the material textures") {
  for (const Sampler& s : scene.samplers) samplers_.emplace_back(context, sampler_desc(s));
  samplers_.emplace_back(context, sampler_desc(Sampler{}));
  const VkSampler default_sampler = samplers_.back().handle();
  // Defaults: what a missing texture multiplies by (white) and a flat tangent-space normal.
  const uint8_t white[4] = {255, 255, 255, 255}, flat[4] = {128, 128, 255, 255};
  images_.push_back(gpu::upload_texture(context, {1, 1, white, true, false, "default white"}));
  images_.push_back(gpu::upload_texture(context, {1, 1, white, false, false, "default linear"}));
  images_.push_back(
      gpu::upload_texture(context, {1, 1, flat, false, false, "default flat normal"}));
  const size_t fallback[VERSOR_TEXTURE_COUNT] = {0, 1, 2, 1, 0, 1, 1, 0, 1, 1, 2, 0, 1, 1, 1, 1, 1};

  std::vector<ImageData> decoded(scene.images.size());
  std::map<std::pair<int32_t, bool>, size_t> uploaded;  // (texture, sRGB) -> image
  struct TextureBinding {
    VkImageView view;
    VkSampler sampler;
  };
  const auto binding = [&](const TextureRef& ref, uint32_t slot) -> TextureBinding {
    if (ref.texture < 0) return {images_[fallback[slot]].view(), default_sampler};
    const Texture& t = scene.textures[size_t(ref.texture)];
    auto [it, inserted] = uploaded.try_emplace({ref.texture, kSrgb[slot]}, 0);
    if (inserted) {
      ImageData& image = decoded[t.image];
      if (image.rgba.empty()) {
        image = scene.images[t.image];
        if (image.rgba.empty()) decode(image);
      }
      images_.push_back(
          gpu::upload_texture(context, {image.width, image.height, image.rgba.data(), kSrgb[slot],
                                        true, scene.name + " " + image.name}));
      it->second = images_.size() - 1;
    }
    return {images_[it->second].view(),
            t.sampler >= 0 ? samplers_[size_t(t.sampler)].handle() : default_sampler};
  };
  for (uint32_t i = 0; i < scene.materials.size(); ++i) {
    const auto refs = textures_of(scene.materials[i]);  // in VERSOR_TEXTURE_* order
    for (uint32_t t = 0; t < VERSOR_TEXTURE_COUNT; ++t) {
      const TextureBinding b = binding(*refs[t].ref, t);
      material_sets_.write_image(i, t, b.view, b.sampler);
    }
  }
}

}  // namespace versor::render
