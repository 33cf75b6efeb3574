// The surface bake against the CPU mesh: every texel whose centre lies inside exactly one triangle
// of the mesh in UV space (and not on an edge) must hold the barycentric interpolation of that
// triangle's world positions and world-to-tangent quaternions, and its handedness, and the world
// area the texel covers: the triangle's world area over the texels its UV triangle spans.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>

#include "assets.h"
#include "gpu_test.h"
#include "versor/error.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/mesh.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "worst.h"

namespace versor::render {
namespace {

using SurfaceBakeTest = test::GpuTest;

struct BakeCheck {
  size_t checked = 0;
  size_t uncovered = 0;  // inside a triangle but not written
  float max_position_error = 0.0f;
  float max_angle_deg = 0.0f;
  float max_area_error = 0.0f;  // relative, against the triangle's world area per texel
  size_t wrong_handedness = 0;
};

// Texel centres strictly inside one triangle (all barycentrics above `margin`) and covered by no
// other are compared with the CPU interpolation.
BakeCheck check_bake(const Mesh& mesh, const Spatial& node, const BakedTexels& texels, UvRect uv) {
  const uint32_t w = texels.extent.width, h = texels.extent.height;
  const auto to_texel = [&](vec2 t) {
    return (t - uv.min) / (uv.max - uv.min) * vec2(float(w), float(h));
  };
  std::vector<int64_t> owner(size_t(w) * h, -1);  // -1 none, -2 several
  std::vector<std::array<float, 3>> weights(owner.size());
  constexpr float margin = 1e-3f;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint32_t* c = &mesh.indices[3 * t];
    const vec2 a = to_texel(mesh.uv_sets[0][c[0]]), b = to_texel(mesh.uv_sets[0][c[1]]),
               d = to_texel(mesh.uv_sets[0][c[2]]);
    const float area = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-9f) continue;
    const vec2 lo = glm::max(glm::floor(glm::min(a, glm::min(b, d))), vec2(0.0f));
    const vec2 hi = glm::min(glm::ceil(glm::max(a, glm::max(b, d))), vec2(float(w), float(h)));
    for (int y = int(lo.y); y < int(hi.y); ++y) {
      for (int x = int(lo.x); x < int(hi.x); ++x) {
        const vec2 p(float(x) + 0.5f, float(y) + 0.5f);
        const float w0 = ((b.x - p.x) * (d.y - p.y) - (d.x - p.x) * (b.y - p.y)) / area;
        const float w1 = ((d.x - p.x) * (a.y - p.y) - (a.x - p.x) * (d.y - p.y)) / area;
        const float w2 = 1.0f - w0 - w1;
        const bool inside = w0 > -margin && w1 > -margin && w2 > -margin;
        if (!inside) continue;
        int64_t& o = owner[size_t(y) * w + size_t(x)];
        const bool clear = w0 > margin && w1 > margin && w2 > margin;
        o = (o == -1 && clear) ? int64_t(t) : -2;  // near an edge or covered twice: not checked
        weights[size_t(y) * w + size_t(x)] = {w0, w1, w2};
      }
    }
  }
  BakeCheck check;
  const quat to_object = glm::conjugate(node.rotation);
  for (size_t i = 0; i < owner.size(); ++i) {
    if (owner[i] < 0) continue;
    const uint32_t* c = &mesh.indices[3 * size_t(owner[i])];
    vec3 position(0.0f);
    vec4 q(0.0f);
    for (int k = 0; k < 3; ++k) {
      position += weights[i][size_t(k)] * node.apply_point(mesh.positions[c[k]]);
      q += weights[i][size_t(k)] * to_vec4(mesh.tangent_frames[c[k]].rotation * to_object);
    }
    q = glm::normalize(q);
    const vec4 baked_position = texels.position[i];
    if (baked_position.w == 0.0f) {
      ++check.uncovered;
      continue;
    }
    ++check.checked;
    check.max_position_error =
        test::worst_of(check.max_position_error, {glm::length(vec3(baked_position) - position)});
    // The rotation between the two, 2 atan2(|vector part|, |scalar part|) of baked * conj(q):
    // accurate for tiny angles, where acos of a dot product is not.
    const glm::dvec4 b = glm::normalize(glm::dvec4(texels.orientation[i])), e = glm::dvec4(q);
    const glm::dvec3 bv(b), ev(e);
    const glm::dvec3 vector = e.w * bv - b.w * ev - glm::cross(bv, ev);
    const double scalar = b.w * e.w + glm::dot(bv, ev);
    const double angle = 2.0 * std::atan2(glm::length(vector), std::abs(scalar));
    check.max_angle_deg = test::worst_of(check.max_angle_deg, {float(glm::degrees(angle))});
    if (baked_position.w != mesh.tangent_frames[c[0]].handedness) ++check.wrong_handedness;
    // The texel's area: the triangle's world area over the texels its UV triangle covers.
    const vec3 pa = node.apply_point(mesh.positions[c[0]]),
               pb = node.apply_point(mesh.positions[c[1]]),
               pc = node.apply_point(mesh.positions[c[2]]);
    const vec2 ta = to_texel(mesh.uv_sets[0][c[0]]), tb = to_texel(mesh.uv_sets[0][c[1]]),
               tc = to_texel(mesh.uv_sets[0][c[2]]);
    const float texel_area =
        0.5f * std::abs((tb.x - ta.x) * (tc.y - ta.y) - (tc.x - ta.x) * (tb.y - ta.y));
    const float expected = 0.5f * glm::length(glm::cross(pb - pa, pc - pa)) / texel_area;
    check.max_area_error = test::worst_of(
        check.max_area_error, {std::abs(texels.area[i] - expected) / std::max(expected, 1e-20f)});
  }
  return check;
}

// In both vertex formats; the compact one against the mesh as the CPU decodes the compact stream
// (what the GPU must see), the float one against the mesh itself.
void bake_and_check(gpu::Context& context, const Scene& scene, uint32_t instance,
                    const std::string& scene_name) {
  for (const VertexFormat format : {VertexFormat::compact, VertexFormat::float32}) {
    const std::string name = scene_name + " (" + to_string(format) + ")";
    GpuScene gpu_scene(context, scene, nullptr, GpuSceneOptions{format});
    SurfaceBaker baker(context);
    const Instance& inst = scene.instances[instance];
    const Mesh& mesh = scene.meshes[inst.mesh];
    const Mesh decoded = format == VertexFormat::compact
                             ? decode_compact_vertices(mesh, compact_vertices(mesh))
                             : mesh;
    const UvRect uv = uv_bounds(mesh);
    const BakedSurface baked = baker.bake(gpu_scene, instance, {192, 160}, uv);
    const BakeCheck c = check_bake(decoded, inst.node_to_world, baker.read_back(baked), uv);
    std::printf(
        "%s: %zu texels checked, %zu uncovered, max position error %.2e, max rotation "
        "error %.4f deg, max texel area error %.2e (relative), %zu wrong handedness\n",
        name.c_str(), c.checked, c.uncovered, double(c.max_position_error), double(c.max_angle_deg),
        double(c.max_area_error), c.wrong_handedness);
    EXPECT_GT(c.checked, 192u * 160u / 10) << name;
    EXPECT_EQ(c.uncovered, 0u) << name;
    // float32 interpolation on both sides; positions are a few units from the origin.
    EXPECT_LT(c.max_position_error, 1e-4f) << name;
    EXPECT_LT(c.max_angle_deg, 0.01f) << name;
    EXPECT_LT(c.max_area_error, 1e-3f) << name;
    EXPECT_EQ(c.wrong_handedness, 0u) << name;
  }
}

TEST_F(SurfaceBakeTest, TorusTexelsMatchTheCpuMesh) {
  bake_and_check(context(), make_default_scene(), 1, "torus");
}

TEST_F(SurfaceBakeTest, MirroredTorusKeepsItsHandedness) {
  // The torus mirrored in x: every frame left-handed (H = -1), which the bake must carry.
  Scene scene = make_default_scene();
  scene.meshes[1] = mirrored_x(scene.meshes[1]);
  ASSERT_EQ(scene.meshes[1].tangent_frames[0].handedness, -1.0f);
  bake_and_check(context(), scene, 1, "mirrored torus");
}

TEST_F(SurfaceBakeTest, RealModelTexelsMatchTheCpuMesh) {
  const auto file = test::asset_model("Avocado/Avocado.gltf");
  VERSOR_REQUIRE_MODEL(file);
  ImportOptions options;
  options.decode_images = false;
  bake_and_check(context(), import_gltf(file, options), 0, "Avocado");
}

TEST_F(SurfaceBakeTest, BadRequestsAreRefusedWithAMessage) {
  const Scene scene = make_default_scene();
  GpuScene gpu_scene(context(), scene);
  SurfaceBaker baker(context());
  EXPECT_THROW(
      {
        try {
          baker.bake(gpu_scene, 7, {16, 16});
        } catch (const Error& e) {
          EXPECT_NE(std::string(e.what()).find("no instance 7"), std::string::npos) << e.what();
          throw;
        }
      },
      Error);
  EXPECT_THROW(baker.bake(gpu_scene, 0, {16, 16}, UvRect{vec2(0.5f), vec2(0.5f)}), Error);
}

}  // namespace
}  // namespace versor::render
