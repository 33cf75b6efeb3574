// Texture sampling as glTF defines it, on the sample models made to test it: TextureSettingsTest's
// wrap modes (each pixel against the texel the file's sampler selects, found on the CPU from the
// geometry, and not with every sampler set to repeat), TextureLinearInterpolationTest's linear
// filtering in linear space (after the sRGB decode), and TextureEncodingTest's colour spaces (the
// textured swatches equal to their factor twins; sRGB where glTF says so, linear for data).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "srgb.h"
#include "texel_oracle.h"
#include "uv_oracle.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using TextureSamplingTest = test::GpuTest;

constexpr VkExtent2D kSize{640, 480};

const std::pair<TangentPath, LightingPath> kPipelines[] = {
    {TangentPath::quat, LightingPath::forward},
    {TangentPath::tbn, LightingPath::forward},
    {TangentPath::quat, LightingPath::deferred}};

std::vector<ImageData> decoded_images(const Scene& scene) {
  std::vector<ImageData> decoded = scene.images;
  for (ImageData& image : decoded)
    if (image.rgba.empty()) decode(image);
  return decoded;
}

// The pixels of the quads whose sampler does not repeat both ways, against the texels the file's
// samplers select.
test::TexelAgreement wrap_agreement(const Scene& file, const gpu::RgbaImage& image,
                                    const std::vector<ImageData>& decoded) {
  const VkExtent2D size{image.width, image.height};
  test::TexelAgreement result;
  for (const Instance& instance : file.instances) {
    const TextureRef& ref = file.materials[instance.material].emissive_texture;
    if (ref.texture < 0) continue;
    const Texture& texture = file.textures[size_t(ref.texture)];
    const Sampler sampler =
        texture.sampler >= 0 ? file.samplers[size_t(texture.sampler)] : Sampler{};
    if (sampler.wrap_u == Wrap::repeat && sampler.wrap_v == Wrap::repeat) continue;
    test::for_each_textured_pixel(
        file, size.width, size.height, instance, file.meshes[instance.mesh].uv_sets[0], 2,
        [&](uint32_t x, uint32_t y, vec2 uv) {
          // The quads are minified about 10 times (512-texel images): the footprint is large.
          const test::Texel texel =
              test::texel_at(decoded[texture.image], uv, sampler.wrap_u, sampler.wrap_v, 16);
          result.count(image, x, y, texel);
        });
  }
  return result;
}

TEST_F(TextureSamplingTest, SettingsTestQuadsWrapAsTheirSamplersSay) {
  const auto file = test::asset_model("TextureSettingsTest/TextureSettingsTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const Scene shown = test::unlit(test::load_framed(file));
  const std::vector<ImageData> decoded = decoded_images(shown);
  Scene repeating = shown;  // the feature removed
  for (Sampler& s : repeating.samplers) s.wrap_u = s.wrap_v = Wrap::repeat;
  OffscreenRenderer renderer(context(), {1024, 768});  // the quads are small in the picture
  GpuScene gpu(context(), shown), gpu_repeating(context(), repeating);
  const test::TexelAgreement without = wrap_agreement(
      shown, renderer.render(gpu_repeating, repeating, nullptr, TangentPath::quat), decoded);
  std::printf("all samplers repeating: %d of %d clamped and mirrored pixels show the texel\n",
              without.agreeing, without.compared);
  EXPECT_LT(without.agreeing * 100, without.compared * 85);
  for (auto [kind, path] : kPipelines) {
    const std::string where = to_string(kind) + " " + to_string(path);
    const test::TexelAgreement with =
        wrap_agreement(shown, renderer.render(gpu, shown, nullptr, kind, path), decoded);
    std::printf("%-14s %d of %d clamped and mirrored pixels show the sampled texel\n",
                where.c_str(), with.agreeing, with.compared);
    ASSERT_GT(with.compared, 1000) << where;
    EXPECT_GE(with.agreeing * 100, with.compared * 98) << where;
  }
}

// The 2x1 texture black | green, filtered linearly with repeat: at u the green channel is the
// linear-space mix of the two texels (centres at u = 0.25 and 0.75).
float interpolated_green(float u) {
  const float s = u * 2.0f - 0.5f;
  const float i = std::floor(s), f = s - i;
  return (int(i) % 2 + 2) % 2 == 0 ? f : 1.0f - f;
}

TEST_F(TextureSamplingTest, LinearInterpolationHappensInLinearSpace) {
  const auto file =
      test::asset_model("TextureLinearInterpolationTest/TextureLinearInterpolationTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const Scene scene = test::load_framed(file);
  OffscreenRenderer renderer(context(), kSize);
  GpuScene gpu(context(), scene);
  // Instance 1: the sphere whose emissive texture is the gradient; its material is unlit (black
  // metal) so that each pixel is the emission.
  const Instance& sphere = scene.instances.at(1);
  ASSERT_GE(scene.materials[sphere.material].emissive_texture.texture, 0);
  for (auto [kind, path] : kPipelines) {
    const std::string where = to_string(kind) + " " + to_string(path);
    const gpu::RgbaImage image = renderer.render(gpu, scene, nullptr, kind, path);
    int compared = 0, linear_agrees = 0, srgb_agrees = 0;
    test::for_each_textured_pixel(
        scene, kSize.width, kSize.height, sphere, scene.meshes[sphere.mesh].uv_sets[0], 2,
        [&](uint32_t x, uint32_t y, vec2 uv) {
          const float mix = interpolated_green(uv.x);
          const float in_linear = test::srgb_255(mix);        // decoded, then filtered
          const float in_srgb = 255.0f * mix;                 // filtered as stored
          if (std::abs(in_linear - in_srgb) < 12.0f) return;  // where the two are told apart
          ++compared;
          const float green = float(image.pixel(x, y)[1]);
          if (std::abs(green - in_linear) <= 4.0f) ++linear_agrees;
          if (std::abs(green - in_srgb) <= 4.0f) ++srgb_agrees;
        });
    // The reference sphere: emissive factor 0.5, what the gradient's middle must show.
    const Instance& reference = scene.instances.at(0);
    int reference_pixels = 0, reference_agrees = 0;
    test::for_each_textured_pixel(scene, kSize.width, kSize.height, reference,
                                  scene.meshes[reference.mesh].uv_sets[0], 4,
                                  [&](uint32_t x, uint32_t y, vec2) {
                                    ++reference_pixels;
                                    const float green = float(image.pixel(x, y)[1]);
                                    if (std::abs(green - test::srgb_255(0.5f)) <= 2.0f)
                                      ++reference_agrees;
                                  });
    std::printf(
        "%-14s %d of %d gradient pixels filtered in linear space, %d as stored; "
        "reference %d of %d\n",
        where.c_str(), linear_agrees, compared, srgb_agrees, reference_agrees, reference_pixels);
    ASSERT_GT(compared, 300) << where;
    EXPECT_GE(linear_agrees * 100, compared * 97) << where;
    EXPECT_LT(srgb_agrees * 100, compared * 10) << where;
    EXPECT_GE(reference_agrees * 100, reference_pixels * 99) << where;
  }
}

// TextureEncodingTest's swatches, rows top to bottom: base colour, emissive, metallic-roughness;
// the first of each row takes the value as a factor, the other three from a 1x1 texture (plain,
// with a gAMA chunk, with an ICC profile; glTF: both to be ignored). Replacing the textured
// materials by their row's factor material must not change the picture; the emissive row is also
// checked against its analytic value, sRGB 136 (linear 0.2462).
TEST_F(TextureSamplingTest, EncodingTestTexturesEqualTheirFactors) {
  const auto file = test::asset_model("TextureEncodingTest/TextureEncodingTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const Scene scene = test::load_framed(file);
  ASSERT_GE(scene.materials.size(), 12u);
  Scene factors = scene;
  for (Instance& instance : factors.instances) {
    if (instance.material < 12) instance.material = instance.material / 4 * 4;
  }
  OffscreenRenderer renderer(context(), kSize);
  GpuScene gpu(context(), scene), gpu_factors(context(), factors);
  for (auto [kind, path] : kPipelines) {
    const std::string where = to_string(kind) + " " + to_string(path);
    const gpu::RgbaImage image = renderer.render(gpu, scene, nullptr, kind, path);
    const gpu::RgbaImage expected = renderer.render(gpu_factors, factors, nullptr, kind, path);
    const auto c = image_metric::compare(expected, image, {3, 0.001});
    std::printf("%-14s textures against factors: %s\n", where.c_str(),
                c.summary({3, 0.001}).c_str());
    EXPECT_TRUE(c.passed) << where;
    // The emissive swatches' centres (black metal: no reflection where it faces the camera;
    // only Fresnel's grazing term towards the rim).
    const vec4 projection =
        scene.camera.perspective(float(kSize.width) / float(kSize.height)).shader_parameters();
    int emissive_agree = 0;
    for (const Instance& instance : scene.instances) {
      if (instance.material < 4 || instance.material >= 8) continue;
      const vec3 centre = scene.camera.camera_to_world.apply_inverse_point(
          instance.node_to_world.apply_point(vec3(0.0f)));
      const int x = int((projection.x * centre.x / -centre.z * 0.5f + 0.5f) * float(kSize.width));
      const int y = int((-projection.y * centre.y / -centre.z * 0.5f + 0.5f) * float(kSize.height));
      bool agrees = true;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const uint8_t* p = image.pixel(uint32_t(x + dx), uint32_t(y + dy));
          agrees = agrees && p[0] <= 2 && std::abs(int(p[1]) - 136) <= 2 && p[2] <= 2;
        }
      if (agrees)
        ++emissive_agree;
      else
        ADD_FAILURE() << where << ": emissive swatch " << instance.material << " at " << x << ","
                      << y << " shows " << int(image.pixel(x, y)[1]) << " green, not 136";
    }
    EXPECT_EQ(emissive_agree, 4) << where;
  }
}

}  // namespace
}  // namespace versor::render
