#include "materials.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "measurements.h"
#include "versor/error.h"
#include "versor/render/resources/environment.h"
#include "versor/render/resources/gbuffer.h"

namespace versor::bench {

namespace {

double frame_ms(Renderer& renderer, VkExtent2D size, render::LightingPath path,
                ShadingModel shading) {
  render::ViewOptions view;
  view.shading = shading;
  return bench::frame_ms(renderer, size, render::TangentPath::quat, path, view);
}

}  // namespace

int run_materials(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
                  int frames) {
  using render::LightingPath;
  const std::vector<std::filesystem::path> models = {
      assets / "WaterBottle/WaterBottle.gltf", assets / "FlightHelmet/FlightHelmet.gltf",
      assets / "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf"};
  for (const auto& m : models)
    if (!std::filesystem::exists(m)) throw Error(m.string() + ": no such file (see --assets)");
  std::printf(
      "metallic-roughness against Phong, %ux%u on %s, quaternion tangents, median GPU time "
      "of %d frames each (the four alternating)\n\n",
      size.width, size.height, renderer.context().device_description().c_str(), frames);
  std::printf(
      "| model | forward Phong (ms) | forward PBR (ms) | deferred Phong (ms) | deferred PBR (ms) "
      "| forward PBR / Phong | deferred PBR / Phong |\n|---|---|---|---|---|---|---|\n");
  for (const auto& file : models) {
    renderer.load_scene(file);
    std::vector<double> fp, fq, dp, dq;
    for (int f = -2; f < frames; ++f) {
      const double a = frame_ms(renderer, size, LightingPath::forward, ShadingModel::phong);
      const double b = frame_ms(renderer, size, LightingPath::forward, ShadingModel::pbr);
      const double c = frame_ms(renderer, size, LightingPath::deferred, ShadingModel::phong);
      const double d = frame_ms(renderer, size, LightingPath::deferred, ShadingModel::pbr);
      if (f < 0) continue;
      fp.push_back(a), fq.push_back(b), dp.push_back(c), dq.push_back(d);
    }
    const double a = median(fp), b = median(fq), c = median(dp), d = median(dq);
    std::printf("| %s | %.2f | %.2f | %.2f | %.2f | %.3f | %.3f |\n", file.stem().string().c_str(),
                a, b, c, d, b / a, d / c);
  }

  // Loading an environment: the upload (half-float conversion, mip chain) and the prefiltering.
  std::printf(
      "\n| environment | uploaded (ms) | prefiltered (ms) | specular chain |\n"
      "|---|---|---|---|\n");
  std::vector<double> upload, prefilter;
  std::string chain;
  for (int i = 0; i < 3; ++i) {
    const render::Environment sky(renderer.context(), procedural_sky());
    upload.push_back(sky.upload_ms());
    prefilter.push_back(sky.prefilter_ms());
    const VkExtent2D e = sky.specular().desc().extent;
    chain = std::to_string(e.width) + "x" + std::to_string(e.height) + ", " +
            std::to_string(sky.specular().desc().mip_levels) + " levels";
  }
  std::printf("| procedural sky 512x256, median of 3 | %.1f | %.1f | %s |\n", median(upload),
              median(prefilter), chain.c_str());

  using render::GBuffer;
  std::printf("\nG-buffer bytes per pixel, depth included: quaternion %u (%s), TBN %u (%s)\n",
              GBuffer::bytes_per_pixel(render::TangentPath::quat),
              GBuffer::describe(render::TangentPath::quat).c_str(),
              GBuffer::bytes_per_pixel(render::TangentPath::tbn),
              GBuffer::describe(render::TangentPath::tbn).c_str());
  return 0;
}

}  // namespace versor::bench
