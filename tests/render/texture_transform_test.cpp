// KHR_texture_transform on TextureTransformTest: every quad's pixels against a CPU oracle that
// finds each pixel's texture coordinate from the geometry (perspective-correct), applies the
// file's offset, rotation and scale as the extension's README defines them, and reads the texel
// from the decoded image; and the picture changes when the transforms are removed. The textures
// are shown unlit (as emission) so that a pixel is its texel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "assets.h"
#include "gpu_test.h"
#include "texel_oracle.h"
#include "uv_oracle.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using TextureTransformTest = test::GpuTest;

constexpr VkExtent2D kSize{400, 300};

// The extension's definition: uv' = T * R * S * uv with R = mat3(cos, sin, 0, -sin, cos, 0, ...)
// in GLSL's column order, written out.
vec2 transformed(const TextureTransform& t, vec2 uv) {
  const vec2 s = uv * t.scale;
  const float c = std::cos(t.rotation), n = std::sin(t.rotation);
  return t.offset + vec2(c * s.x + n * s.y, -n * s.x + c * s.y);
}

// At a grid of pixels inside every textured quad, compares the GPU's pixel with the texel the
// oracle finds (tests/support/uv_oracle.h).
test::TexelAgreement compare_with_oracle(const Scene& scene, const gpu::RgbaImage& image,
                                         const std::vector<ImageData>& decoded,
                                         bool apply_transform) {
  test::TexelAgreement result;
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    const TextureRef& ref = scene.materials[instance.material].emissive_texture;
    if (ref.texture < 0) continue;
    const ImageData& texture = decoded[scene.textures[size_t(ref.texture)].image];
    const std::vector<vec2>& uvs = mesh.uv_sets.at(ref.uv_set);
    test::for_each_textured_pixel(
        scene, kSize.width, kSize.height, instance, uvs, 5, [&](uint32_t x, uint32_t y, vec2 uv) {
          // The file's sampler clamps.
          const test::Texel texel =
              test::texel_at(texture, apply_transform ? transformed(ref.transform, uv) : uv,
                             Wrap::clamp_to_edge, Wrap::clamp_to_edge);
          result.count(image, x, y, texel);
        });
  }
  return result;
}

TEST_F(TextureTransformTest, EveryQuadShowsTheTexelsTheTransformsSelect) {
  const auto file = test::asset_model("TextureTransformTest/TextureTransformTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = test::load_framed(file);
  std::vector<ImageData> decoded = scene.images;
  for (ImageData& image : decoded)
    if (image.rgba.empty()) decode(image);
  const Scene shown = test::unlit(scene);
  Scene untransformed = shown;  // the feature removed
  for (Material& m : untransformed.materials) m.emissive_texture.transform = TextureTransform{};
  OffscreenRenderer renderer(context(), kSize);
  GpuScene gpu(context(), shown), gpu_untransformed(context(), untransformed);
  for (auto [kind, path] : {std::pair{TangentPath::quat, LightingPath::forward},
                            std::pair{TangentPath::tbn, LightingPath::forward},
                            std::pair{TangentPath::quat, LightingPath::deferred}}) {
    const std::string where = to_string(kind) + " " + to_string(path);
    const auto image = renderer.render(gpu, shown, nullptr, kind, path);
    const auto plain = renderer.render(gpu_untransformed, untransformed, nullptr, kind, path);
    const test::TexelAgreement with = compare_with_oracle(shown, image, decoded, true);
    const test::TexelAgreement against_plain = compare_with_oracle(shown, plain, decoded, true);
    std::printf(
        "%-14s %d of %d pixels agree with the transformed texels; without the transforms "
        "%d of %d\n",
        where.c_str(), with.agreeing, with.compared, against_plain.agreeing,
        against_plain.compared);
    ASSERT_GT(with.compared, 500) << where;
    EXPECT_GE(with.agreeing * 100, with.compared * 98) << where;
    EXPECT_LT(against_plain.agreeing * 100, against_plain.compared * 70) << where;
  }
}

}  // namespace
}  // namespace versor::render
