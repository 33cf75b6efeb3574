// GPU fur against its CPU twin and against what the strands must keep: fur on the default
// scene's torus matches the CPU twin point by point after a second of steps; a seed grows the
// same fur every run and another seed other fur; every segment keeps its length within 1% while
// a skinned tube swings under strong gravity; the roots sit on the CPU's dual-quaternion skinning
// of the same surface points; without gravity the strands settle into the rest shape of the
// *current* pose; drawn, fur changes the picture, forward and deferred frames agree on it, and
// its shadow only darkens the scene.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "gpu_test.h"
#include "readback.h"
#include "surface_effects.h"
#include "versor/error.h"

namespace versor::render {
namespace {

using FurTest = test::SurfaceEffectTest;
using test::kTorus;

FurSettings settings() {
  FurSettings s;
  s.strands = 3000;
  s.segments = 6;
  s.length = 0.15f;
  s.curl = 0.08f;
  s.clumping = 0.4f;
  s.clumps = 64;
  s.seed = 5;
  return s;
}

std::vector<vec3> run_on_gpu(gpu::Context& context, SurfaceFur& fur, float time) {
  test::step_until(context, fur, time, "stepping fur");
  const size_t n = size_t(fur.settings().strands) * (fur.settings().segments + 1);
  const std::vector<vec4> raw = test::read_vec4s(context, fur.points(), n * 2);
  std::vector<vec3> out(n);
  for (size_t i = 0; i < n; ++i) out[i] = vec3(raw[2 * i]);
  return out;
}

BakedSurfaceView view_of(const BakedTexels& texels, const SurfaceFur& fur) {
  return {texels.position, texels.orientation, texels.extent.width, &fur.distribution()};
}

TEST_F(FurTest, GpuFurMatchesItsCpuTwin) {
  const FurSettings s = settings();
  SurfaceFur gpu(context(), gpu_scene(), scene(), kTorus, s);
  const std::vector<vec3> on_gpu = run_on_gpu(context(), gpu, 1.0f);
  EXPECT_EQ(gpu.steps(), 60u);
  const BakedTexels texels = SurfaceBaker(context()).read_back(gpu.baked());
  FurSimulation cpu(s, grow_strands(s, view_of(texels, gpu)), view_of(texels, gpu));
  for (int k = 0; k < 60; ++k) cpu.step();
  float worst = 0.0f, moved = 0.0f;
  const uint32_t n = s.segments + 1;
  for (size_t i = 0; i < on_gpu.size(); ++i) {
    worst = std::max(worst, glm::length(on_gpu[i] - cpu.points()[i].position));
    // How far gravity took the point from its rest shape: what the comparison is about.
    if (i % n != 0)
      moved = std::max(
          moved, glm::length(on_gpu[i] - strand_rest_point(s, cpu.strands()[i / n],
                                                           view_of(texels, gpu), uint32_t(i % n))));
  }
  std::printf(
      "%u strands x %u segments after 60 steps: GPU against CPU %.2e at most; gravity moved the "
      "points up to %.3f from their unclumped rest shape\n",
      s.strands, s.segments, double(worst), double(moved));
  EXPECT_LT(worst, 1e-4f);
  EXPECT_GT(moved, 0.02f) << "the strands did not move: the comparison proves nothing";
}

TEST_F(FurTest, ASeedGrowsTheSameFurEveryRun) {
  const auto points_of = [&](uint32_t seed) {
    FurSettings s = settings();
    s.seed = seed;
    SurfaceFur fur(context(), gpu_scene(), scene(), kTorus, s);
    return run_on_gpu(context(), fur, 0.5f);
  };
  const auto a = points_of(5), b = points_of(5), c = points_of(6);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(vec3)), 0);
  size_t same = 0;
  for (size_t i = 0; i < a.size(); ++i) same += a[i] == c[i];
  EXPECT_LT(same, a.size() / 100) << "another seed should grow other fur";
}

// The texel's centre as a point of the mesh: the triangle its UV falls in and the barycentric
// weights there, so that the CPU can skin the very point the bake rasterized.
struct SurfacePoint {
  uint32_t triangle = UINT32_MAX;
  vec3 weights{0.0f};
};

SurfacePoint surface_point(const Mesh& mesh, const BakedSurface& baked, uint32_t texel) {
  const uint32_t w = baked.extent.width, h = baked.extent.height;
  const vec2 uv = baked.uv.min + (vec2(float(texel % w), float(texel / w)) + 0.5f) /
                                     vec2(float(w), float(h)) * (baked.uv.max - baked.uv.min);
  for (uint32_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const vec2 a = mesh.uv_sets[0][mesh.indices[t]], b = mesh.uv_sets[0][mesh.indices[t + 1]],
               c = mesh.uv_sets[0][mesh.indices[t + 2]];
    const float d = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (d == 0.0f) continue;
    const float wb = ((uv.x - a.x) * (c.y - a.y) - (c.x - a.x) * (uv.y - a.y)) / d;
    const float wc = ((b.x - a.x) * (uv.y - a.y) - (uv.x - a.x) * (b.y - a.y)) / d;
    if (wb >= -1e-5f && wc >= -1e-5f && wb + wc <= 1.0f + 1e-5f)
      return {t / 3, vec3(1.0f - wb - wc, wb, wc)};
  }
  return {};
}

// Fur on the skinned tube: the tube's size asks for longer strands than the torus's.
FurSettings tube_settings(uint32_t strands, vec3 gravity) {
  FurSettings s = settings();
  s.strands = strands;
  s.length = 0.3f;
  s.gravity = gravity;
  return s;
}

// The skinned tube swings through its animation under five times Earth's gravity: every segment
// keeps its length within 1%, and every root is the CPU's dual-quaternion skinning of the same
// surface point.
TEST_F(FurTest, OnASkinnedTubeRootsTrackTheSkinAndSegmentsKeepTheirLengths) {
  test::SkinnedTube tube(context(), 0.0f);
  FurSettings s = tube_settings(800, vec3(0.0f, -49.0f, 0.0f));
  s.segments = 8;
  s.damping = 1.0f;
  SurfaceFur fur(context(), tube.gpu_scene, tube.scene, 0, s);
  ASSERT_TRUE(fur.follows_pose());
  const Mesh& mesh = tube.mesh();
  const uint32_t n = s.segments + 1;
  float worst_stretch = 0.0f, worst_root = 0.0f, root_moved = 0.0f;
  std::vector<vec3> first_roots;
  for (int frame = 1; frame <= 12; ++frame) {
    const float time = float(frame) * 0.25f;
    tube.pose(time);
    const std::vector<vec3> points = run_on_gpu(context(), fur, time);
    const std::vector<vec3> posed = tube.skinned_positions();
    const float size = test::box_size(posed);
    for (uint32_t k = 0; k < s.strands; ++k) {
      const Strand& strand = fur.strands()[k];
      for (uint32_t j = 1; j < n; ++j) {
        const float length = glm::length(points[k * n + j] - points[k * n + j - 1]);
        worst_stretch = std::max(worst_stretch, std::abs(length / strand.segment_length - 1.0f));
      }
      const SurfacePoint at = surface_point(mesh, fur.baked(), strand.texel);
      ASSERT_NE(at.triangle, UINT32_MAX) << "strand " << k << "'s texel is on no triangle";
      const uint32_t* t = &mesh.indices[at.triangle * 3];
      const vec3 skinned =
          at.weights.x * posed[t[0]] + at.weights.y * posed[t[1]] + at.weights.z * posed[t[2]];
      worst_root = std::max(worst_root, glm::length(points[k * n] - skinned) / size);
      if (frame == 1)
        first_roots.push_back(points[k * n]);
      else
        root_moved = std::max(root_moved, glm::length(points[k * n] - first_roots[k]) / size);
    }
  }
  std::printf(
      "%u strands x %u segments over 3 s of the tube's animation: segment lengths within %.2e "
      "of their rest lengths; roots within %.2e of the tube's size from the CPU-skinned surface "
      "point (the roots moved up to %.3f of it)\n",
      s.strands, s.segments, double(worst_stretch), double(worst_root), double(root_moved));
  EXPECT_LT(worst_stretch, 0.01f);
  EXPECT_LT(worst_root, 1e-4f);
  EXPECT_GT(root_moved, 0.05f) << "the pose did not move the roots: nothing was tracked";
}

// With no gravity the strands settle into their rest shape, and it is the rest shape in the
// surface frame of the current pose: after the tube bends, the points are at the rest points of
// the new bake, not of the one they grew on.
TEST_F(FurTest, StrandsSettleIntoTheRestShapeOfTheCurrentPose) {
  test::SkinnedTube tube(context(), 0.0f);
  FurSettings s = tube_settings(500, vec3(0.0f));
  s.clumping = 0.0f;
  SurfaceFur fur(context(), tube.gpu_scene, tube.scene, 0, s);
  const BakedTexels grown = SurfaceBaker(context()).read_back(fur.baked());
  tube.pose(1.0f);
  const std::vector<vec3> points = run_on_gpu(context(), fur, 4.0f);  // 240 steps in one pose
  const BakedTexels now = SurfaceBaker(context()).read_back(fur.baked());
  const uint32_t n = s.segments + 1;
  float to_current = 0.0f, to_grown = 0.0f;
  for (uint32_t k = 0; k < s.strands; ++k)
    for (uint32_t j = 1; j < n; ++j) {
      const Strand& strand = fur.strands()[k];
      to_current = std::max(
          to_current,
          glm::length(points[k * n + j] - strand_rest_point(s, strand, view_of(now, fur), j)));
      to_grown = std::max(
          to_grown,
          glm::length(points[k * n + j] - strand_rest_point(s, strand, view_of(grown, fur), j)));
    }
  std::printf(
      "settled without gravity: points within %.2e of the current pose's rest shape, up to %.3f "
      "from the shape they grew in (strand length %.2f)\n",
      double(to_current), double(to_grown), double(s.length));
  EXPECT_LT(to_current, 1e-3f * s.length);
  EXPECT_GT(to_grown, 0.1f * s.length);
}

// Drawn: fur changes the picture; forward and deferred frames agree on it; casting into the
// shadow maps changes the picture only by darkening it.
TEST_F(FurTest, FurIsDrawnAlikeForwardAndDeferredAndCastsShadows) {
  const Scene scene = make_default_scene();
  GpuSceneOptions shadowed;
  shadowed.shadows.enabled = true;
  GpuScene gpu_scene(context(), scene, nullptr, shadowed);
  FurSettings s = settings();
  s.strands = 20000;
  gpu_scene.update_frame(scene, {320, 240});
  const vec4 bare = gpu_scene.shadows().plan().views.at(0).projection;
  SurfaceFur fur(context(), gpu_scene, scene, kTorus, s);
  run_on_gpu(context(), fur, 0.5f);
  // The shadow views now hold the fur: the first cascade's depth range (1 / (far - near) in its
  // orthographic numbers) is deeper than for the bare torus.
  gpu_scene.update_frame(scene, {320, 240});
  const vec4 furred = gpu_scene.shadows().plan().views.at(0).projection;
  EXPECT_LT(furred.z, bare.z) << "the shadow views were not widened for the fur";
  OffscreenRenderer renderer(context(), {320, 240});
  const FurPass pass(context(), OffscreenRenderer::kColorFormat);
  const Overlay overlay = test::fur_layer(pass, gpu_scene, fur, FurLook{});
  const test::EffectPictures drawn = test::draw_effect(renderer, gpu_scene, scene, overlay);
  const gpu::RgbaImage& forward = drawn.forward;
  Overlay no_shadow = overlay;
  no_shadow.cast = {};
  const auto unshadowed = renderer.render(gpu_scene, scene, nullptr, TangentPath::quat,
                                          LightingPath::forward, no_shadow);
  const auto cast = image_metric::compare(unshadowed, forward, test::kAgreement);
  size_t darker = 0, lighter = 0;
  for (size_t i = 0; i < forward.pixels.size(); i += 4) {
    int sum_with = 0, sum_without = 0;
    for (int c = 0; c < 3; ++c)
      sum_with += forward.pixels[i + c], sum_without += unshadowed.pixels[i + c];
    darker += sum_with < sum_without - 6;
    lighter += sum_with > sum_without + 6;
  }
  std::printf(
      "fur, deferred against forward: %s\n without fur: %s\n without its shadow: %s\n pixels its "
      "shadow darkens: %zu, lightens: %zu\n",
      drawn.paths.summary(test::kAgreement).c_str(), drawn.shown.summary(test::kAgreement).c_str(),
      cast.summary(test::kAgreement).c_str(), darker, lighter);
  EXPECT_TRUE(drawn.paths.passed);
  EXPECT_FALSE(drawn.shown.passed) << "the fur is not drawn";
  EXPECT_GT(darker, 200u) << "the fur casts no shadow";
  EXPECT_EQ(lighter, 0u) << "a shadow lightened the picture";
}

TEST_F(FurTest, BadFurIsRefusedWithAMessage) {
  const auto message = [&](uint32_t instance, const FurSettings& s) -> std::string {
    try {
      SurfaceFur(context(), gpu_scene(), scene(), instance, s);
    } catch (const Error& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(message(99, settings()).find("instance 99"), std::string::npos);
  FurSettings none = settings();
  none.strands = 0;
  EXPECT_NE(message(kTorus, none).find("no strands"), std::string::npos);
  FurSettings long_jitter = settings();
  long_jitter.length_jitter = 1.0f;
  EXPECT_NE(message(kTorus, long_jitter).find("jitter"), std::string::npos);
  FurSettings nan = settings();
  nan.gravity.y = NAN;
  EXPECT_NE(message(kTorus, nan).find("finite"), std::string::npos);
}

}  // namespace
}  // namespace versor::render
