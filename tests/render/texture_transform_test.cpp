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
#include "versor/render/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

using TextureTransformTest = test::GpuTest;

constexpr VkExtent2D kSize{400, 300};

// Every material's base colour texture shown as emission, nothing lit.
Scene unlit(Scene scene) {
  for (Material& m : scene.materials) {
    m.emissive_texture = m.base_color_texture;
    m.emissive = m.base_color_texture.texture >= 0 ? vec3(1.0f) : vec3(0.0f);
    m.base_color = vec3(0.0f);
    m.base_color_texture.texture = -1;
    m.specular = 0.0f;
  }
  scene.lights.clear();
  scene.light.color = vec3(0.0f);
  scene.ambient = vec3(0.0f);
  scene.shading = ShadingModel::phong;
  return scene;
}

// The extension's definition: uv' = T * R * S * uv with R = mat3(cos, sin, 0, -sin, cos, 0, ...)
// in GLSL's column order, written out.
vec2 transformed(const TextureTransform& t, vec2 uv) {
  const vec2 s = uv * t.scale;
  const float c = std::cos(t.rotation), n = std::sin(t.rotation);
  return t.offset + vec2(c * s.x + n * s.y, -n * s.x + c * s.y);
}

struct Texel {
  bool uniform;  // the 3x3 texels around it agree (linear filtering changes nothing)
  glm::ivec3 rgb;
};

Texel texel_at(const ImageData& image, vec2 uv) {
  const auto at = [&](int x, int y) {
    x = std::clamp(x, 0, int(image.width) - 1), y = std::clamp(y, 0, int(image.height) - 1);
    const uint8_t* p = &image.rgba[(size_t(y) * image.width + size_t(x)) * 4];
    return glm::ivec3(p[0], p[1], p[2]);
  };
  uv = glm::clamp(uv, vec2(0.0f), vec2(1.0f));  // the file's sampler clamps
  const int x = int(uv.x * float(image.width)), y = int(uv.y * float(image.height));
  const glm::ivec3 centre = at(x, y);
  bool uniform = true;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const glm::ivec3 d = glm::abs(at(x + dx, y + dy) - centre);
      uniform = uniform && std::max({d.x, d.y, d.z}) <= 3;
    }
  return {uniform, centre};
}

struct Agreement {
  int compared = 0, agreeing = 0;
};

// Projects every triangle of every instance and, at a grid of pixel centres inside it, compares
// the GPU's pixel with the texel the oracle finds.
Agreement compare_with_oracle(const Scene& scene, const gpu::RgbaImage& image,
                              const std::vector<ImageData>& decoded, bool apply_transform) {
  Agreement result;
  const vec4 p =
      scene.camera.perspective(float(kSize.width) / float(kSize.height)).shader_parameters();
  for (const Instance& instance : scene.instances) {
    const Mesh& mesh = scene.meshes[instance.mesh];
    const TextureRef& ref = scene.materials[instance.material].emissive_texture;
    if (ref.texture < 0) continue;
    const ImageData& texture = decoded[scene.textures[size_t(ref.texture)].image];
    const std::vector<vec2>& uvs = ref.uv_set == 1 && !mesh.uvs1.empty() ? mesh.uvs1 : mesh.uvs;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
      vec2 screen[3];
      float inverse_depth[3];
      for (int k = 0; k < 3; ++k) {
        const vec3 world = instance.node_to_world.apply_point(mesh.positions[mesh.indices[t + k]]);
        const vec3 c = scene.camera.camera_to_world.apply_inverse_point(world);
        const vec2 ndc(p.x * c.x / -c.z, -p.y * c.y / -c.z);
        screen[k] = (ndc * 0.5f + 0.5f) * vec2(kSize.width, kSize.height);
        inverse_depth[k] = 1.0f / -c.z;
      }
      const float area = (screen[1].x - screen[0].x) * (screen[2].y - screen[0].y) -
                         (screen[2].x - screen[0].x) * (screen[1].y - screen[0].y);
      if (std::abs(area) < 1.0f) continue;
      for (uint32_t y = 2; y < kSize.height; y += 5) {
        for (uint32_t x = 2; x < kSize.width; x += 5) {
          const vec2 q(float(x) + 0.5f, float(y) + 0.5f);
          float b[3];
          for (int k = 0; k < 3; ++k) {
            const vec2 a = screen[(k + 1) % 3], c = screen[(k + 2) % 3];
            b[k] = ((c.x - a.x) * (q.y - a.y) - (q.x - a.x) * (c.y - a.y)) / area;
          }
          // Two pixels inside, away from the edges (where the quads' neighbours may show).
          if (b[0] < 0.02f || b[1] < 0.02f || b[2] < 0.02f) continue;
          vec2 uv(0.0f);
          float w = 0.0f;
          for (int k = 0; k < 3; ++k) {
            uv += b[k] * inverse_depth[k] * uvs[mesh.indices[t + k]];
            w += b[k] * inverse_depth[k];
          }
          uv /= w;
          const Texel texel =
              texel_at(texture, apply_transform ? transformed(ref.transform, uv) : uv);
          if (!texel.uniform) continue;
          ++result.compared;
          const uint8_t* pixel = image.pixel(x, y);
          const glm::ivec3 d = glm::abs(glm::ivec3(pixel[0], pixel[1], pixel[2]) - texel.rgb);
          if (std::max({d.x, d.y, d.z}) <= 6) ++result.agreeing;
        }
      }
    }
  }
  return result;
}

TEST_F(TextureTransformTest, EveryQuadShowsTheTexelsTheTransformsSelect) {
  const auto file = test::assets_dir() / "TextureTransformTest" / "TextureTransformTest.gltf";
  VERSOR_REQUIRE_MODEL(file);
  Scene scene = import_gltf(file);
  use_default_view(scene);
  std::vector<ImageData> decoded = scene.images;
  for (ImageData& image : decoded)
    if (image.rgba.empty()) decode(image);
  const Scene shown = unlit(scene);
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
    const Agreement with = compare_with_oracle(shown, image, decoded, true);
    const Agreement against_plain = compare_with_oracle(shown, plain, decoded, true);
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
