// Surface sampling on the GPU against the CPU and against the mesh, on a UV sphere (its texels
// shrink towards the poles, so sampling by texel alone would crowd the poles): every GPU sample is
// the texel the CPU's pick_texel chooses for the same random bits, holding that texel's baked
// values; the samples lie on the mesh with its interpolated frame; they fall on the mesh's
// regions in proportion to their area (a chi-square test over 128 regions, which sampling
// without the area weights fails); and a seed gives the same samples every time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "gpu_test.h"
#include "shared/random.h"
#include "shared/surface_bake.h"
#include "versor/error.h"
#include "versor/geometry/area_distribution.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/gpu/commands.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/effects/surface_bake.h"
#include "versor/render/effects/surface_sampler.h"

namespace versor::render {
namespace {

using SurfaceSamplingTest = test::GpuTest;

constexpr uint32_t kSegments = 32, kRings = 16;

Scene sphere_scene() {
  Scene scene;
  scene.name = "sampled sphere";
  Mesh sphere = uv_sphere(1.0f, kSegments, kRings, false);
  make_hemisphere_consistent(sphere);
  scene.meshes = {sphere};
  scene.materials = {Material{}};
  // Turned, moved and scaled, so that world and mesh space differ.
  const quat turn = glm::angleAxis(0.6f, glm::normalize(vec3(1.0f, 2.0f, 0.5f)));
  scene.instances = {{"sphere", 0, 0, Spatial{turn, vec3(1.0f, 2.0f, -3.0f), 2.0f}}};
  return scene;
}

std::vector<shader::GpuSurfaceSample> sample_on_gpu(gpu::Context& context,
                                                    const BakedSurface& baked,
                                                    const SurfaceDistribution& tables,
                                                    uint32_t seed, uint32_t count) {
  const VkDeviceSize bytes = VkDeviceSize(count) * sizeof(shader::GpuSurfaceSample);
  const gpu::Buffer samples(context, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                            gpu::MemoryUsage::readback, "surface samples");
  const SurfaceSampler sampler(context);
  gpu::submit_and_wait(context, "sampling a surface", [&](VkCommandBuffer cmd) {
    sampler.record(cmd, baked, tables, seed, count, samples);
  });
  std::vector<shader::GpuSurfaceSample> out(count);
  std::memcpy(out.data(), samples.mapped(), size_t(bytes));
  return out;
}

// Which of the 128 regions (16 rings x 8 sectors of 4 segments) a mesh-space point of the
// sphere's surface is in. A flat triangle of ring r lies between the heights of its two vertex
// rings, and one of sector s between the two half-planes through the axis at its longitudes.
uint32_t region_of(const vec3& p) {
  uint32_t ring = 0;
  while (ring + 1 < kRings && p.y < std::cos(3.14159265f * float(ring + 1) / float(kRings))) ++ring;
  float phi = std::atan2(p.z, p.x);
  if (phi < 0.0f) phi += 2.0f * 3.14159265f;
  const uint32_t sector = std::min(uint32_t(phi / (2.0f * 3.14159265f) * 8.0f), 7u);
  return ring * 8 + sector;
}

// Pearson's statistic of `counts` against `expected` shares, and the 0.1% critical value for its
// degrees of freedom (Wilson-Hilferty).
struct ChiSquare {
  double statistic = 0.0, critical = 0.0;
};
ChiSquare chi_square(const std::vector<double>& counts, const std::vector<double>& shares) {
  double n = 0.0;
  for (double c : counts) n += c;
  ChiSquare out;
  for (size_t i = 0; i < counts.size(); ++i) {
    const double e = n * shares[i];
    out.statistic += (counts[i] - e) * (counts[i] - e) / e;
  }
  const double k = double(counts.size() - 1), z = 3.0902;  // the 99.9th percentile of N(0, 1)
  out.critical = k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3.0);
  return out;
}

TEST_F(SurfaceSamplingTest, SamplesAreUniformByAreaOnTheMeshAndReproducible) {
  const Scene scene = sphere_scene();
  GpuScene gpu_scene(context(), scene);
  const SurfaceBaker baker(context());
  const Mesh& mesh = scene.meshes[0];
  const Spatial& node = scene.instances[0].node_to_world;
  const BakedSurface baked = baker.bake(gpu_scene, 0, {1024, 512}, uv_bounds(mesh));
  const BakedTexels texels = baker.read_back(baked);
  const AreaDistribution distribution = area_distribution(texels.area);
  const SurfaceDistribution tables = upload_surface_distribution(context(), distribution, "sphere");

  // The bake's areas add up to the mesh's world area.
  double mesh_area = 0.0;
  std::vector<double> region_area(kRings * 8, 0.0);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const vec3 a = mesh.positions[mesh.indices[3 * t]], b = mesh.positions[mesh.indices[3 * t + 1]],
               c = mesh.positions[mesh.indices[3 * t + 2]];
    const double area = 0.5 * double(glm::length(glm::cross(b - a, c - a))) * 4.0;  // scale 2
    mesh_area += area;
    region_area[region_of((a + b + c) / 3.0f)] += area;
  }
  std::printf("mesh area %.4f, the bake's texels add up to %.4f over %zu covered texels\n",
              mesh_area, distribution.total_area, distribution.texels.size());
  EXPECT_NEAR(distribution.total_area / mesh_area, 1.0, 0.005);

  constexpr uint32_t kCount = 200000, kSeed = 7;
  const auto samples = sample_on_gpu(context(), baked, tables, kSeed, kCount);
  // Every sample is the CPU's pick for the same bits, with that texel's baked values.
  size_t differ = 0;
  for (uint32_t i = 0; i < kCount; ++i) {
    const uint32_t k = pick_texel(distribution, shader::random_bits(kSeed, i, 0));
    const uint32_t texel = distribution.texels[k];
    const bool same = samples[i].texel.y == k && samples[i].texel.x == texel &&
                      samples[i].position == texels.position[texel] &&
                      samples[i].orientation == texels.orientation[texel];
    differ += !same;
  }
  EXPECT_EQ(differ, 0u) << "GPU samples that are not the CPU's pick";

  // On the mesh, with its frame: every 100th sample against the point of the mesh at its texel's
  // centre in UV space, found among the CPU mesh's UV triangles, and the frame interpolated
  // there (from the frames the GPU reads: the compact stream's). Found by UV, not by nearness
  // in the world: where a mesh's frames are not continuous (the pole's fan of vertices, one per
  // column) two triangles meet in the world with different frames.
  const Mesh decoded = decode_compact_vertices(mesh, compact_vertices(mesh));
  const UvRect uv = uv_bounds(mesh);
  const quat to_object = glm::conjugate(node.rotation);
  float worst_distance = 0.0f, worst_angle = 0.0f;
  size_t unfound = 0;
  for (uint32_t i = 0; i < kCount; i += 100) {
    const uint32_t texel = samples[i].texel.x;
    const vec2 at =
        uv.min +
        (vec2(float(texel % baked.extent.width), float(texel / baked.extent.width)) + 0.5f) /
            vec2(baked.extent.width, baked.extent.height) * (uv.max - uv.min);
    bool found = false;
    for (size_t t = 0; t < mesh.triangle_count() && !found; ++t) {
      const uint32_t* c = &mesh.indices[3 * t];
      const vec2 a = mesh.uv_sets[0][c[0]], b = mesh.uv_sets[0][c[1]], d = mesh.uv_sets[0][c[2]];
      const float area = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
      if (area == 0.0f) continue;
      const float w0 = ((b.x - at.x) * (d.y - at.y) - (d.x - at.x) * (b.y - at.y)) / area;
      const float w1 = ((d.x - at.x) * (a.y - at.y) - (a.x - at.x) * (d.y - at.y)) / area;
      const float w2 = 1.0f - w0 - w1;
      if (w0 < 1e-4f || w1 < 1e-4f || w2 < 1e-4f) continue;  // near an edge: either side's
      found = true;
      const vec3 on_mesh =
          w0 * mesh.positions[c[0]] + w1 * mesh.positions[c[1]] + w2 * mesh.positions[c[2]];
      worst_distance =
          std::max(worst_distance,
                   glm::length(node.apply_inverse_point(vec3(samples[i].position)) - on_mesh));
      const vec4 q = glm::normalize(w0 * to_vec4(decoded.tangent_frames[c[0]].rotation * to_object) +
                                    w1 * to_vec4(decoded.tangent_frames[c[1]].rotation * to_object) +
                                    w2 * to_vec4(decoded.tangent_frames[c[2]].rotation * to_object));
      // The rotation between the two, 2 atan2(|vector part|, |scalar part|) of sample * conj(q)
      // in double: acos of a float dot product cannot resolve angles this small.
      const glm::dvec4 g = glm::normalize(glm::dvec4(samples[i].orientation)), e = glm::dvec4(q);
      const glm::dvec3 gv(g), ev(e);
      const double scalar = g.w * e.w + glm::dot(gv, ev);
      const double angle =
          2.0 * std::atan2(glm::length(e.w * gv - g.w * ev - glm::cross(gv, ev)), std::abs(scalar));
      worst_angle = std::max(worst_angle, float(glm::degrees(angle)));
    }
    unfound += !found;
  }
  std::printf(
      "%u samples (%zu next to an edge, not checked): farthest from the mesh %.2e (of a "
      "radius of 1), frame off by at most %.4f degrees\n",
      kCount / 100, unfound, double(worst_distance), double(worst_angle));
  EXPECT_LT(unfound, size_t(kCount / 100 / 20));
  EXPECT_LT(worst_distance, 1e-4f * 2.0f);  // the mesh spans 2 units in mesh space
  EXPECT_LT(worst_angle, 0.05f);

  // Uniform by area: the samples' regions against the regions' shares of the area; and the same
  // test failed by sampling that gives every covered texel the same weight.
  const auto region_counts = [&](const std::vector<shader::GpuSurfaceSample>& s) {
    std::vector<double> counts(kRings * 8, 0.0);
    for (const auto& sample : s)
      counts[region_of(node.apply_inverse_point(vec3(sample.position)))] += 1.0;
    return counts;
  };
  std::vector<double> shares(region_area.size());
  for (size_t r = 0; r < shares.size(); ++r) shares[r] = region_area[r] / mesh_area;
  const ChiSquare by_area = chi_square(region_counts(samples), shares);
  std::vector<float> flat(texels.area.size());
  for (size_t t = 0; t < flat.size(); ++t) flat[t] = texels.area[t] > 0.0f ? 1.0f : 0.0f;
  const AreaDistribution by_texel = area_distribution(flat);
  const ChiSquare unweighted = chi_square(
      region_counts(sample_on_gpu(
          context(), baked, upload_surface_distribution(context(), by_texel, "sphere, by texel"),
          kSeed, kCount)),
      shares);
  std::printf(
      "chi-square over %zu regions: by area %.1f, by texel alone %.1f (0.1%% critical "
      "value %.1f)\n",
      shares.size(), by_area.statistic, unweighted.statistic, by_area.critical);
  EXPECT_LT(by_area.statistic, by_area.critical);
  EXPECT_GT(unweighted.statistic, 10.0 * unweighted.critical);

  // Reproducible: the same seed gives the same samples, another seed others.
  const auto again = sample_on_gpu(context(), baked, tables, kSeed, kCount);
  const auto other = sample_on_gpu(context(), baked, tables, kSeed + 1, kCount);
  size_t repeated = 0, same_as_other = 0;
  for (uint32_t i = 0; i < kCount; ++i) {
    repeated += std::memcmp(&again[i], &samples[i], sizeof(samples[i])) == 0;
    same_as_other += other[i].texel.x == samples[i].texel.x;
  }
  EXPECT_EQ(repeated, size_t(kCount));
  EXPECT_LT(same_as_other, size_t(kCount / 100));
}

TEST_F(SurfaceSamplingTest, ABakeWithNoSurfaceIsRefusedWithAMessage) {
  try {
    upload_surface_distribution(context(), AreaDistribution{}, "empty bake");
    FAIL() << "an empty distribution was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("empty bake: no texel"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace versor::render
