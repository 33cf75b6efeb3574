// Import of every model in the shared assets folder, with the checks of the asset pipeline:
// frames reproduce the file's NORMAL/TANGENT, hemisphere property on every triangle, no new
// boundary edges, at most two added faces per odd triangle.
#include "versor/scene/gltf_import.h"
#include "hemisphere_oracle.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "assets.h"
#include "refusal.h"
#include "versor/error.h"
#include "versor/geometry/mesh_topology.h"

namespace versor {
namespace {

class AssetModel : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(AssetModel, ImportsWithConsistentFramesAndNoCracks) {
  const std::filesystem::path file = GetParam();
  ImportOptions plain;
  plain.hemisphere = false;
  plain.decode_images = false;
  ImportReport report;
  const Scene scene = import_gltf(file, plain, &report);
  ASSERT_FALSE(scene.meshes.empty());
  size_t v_before = 0, v_after = 0, v_after_plain = 0, f_before = 0, f_after = 0, f_after_plain = 0,
         odd = 0;
  size_t negative_plain = 0;
  float normal_error = 0.0f, tangent_error = 0.0f;
  const auto start = std::chrono::steady_clock::now();
  for (size_t i = 0; i < report.primitives.size(); ++i) {
    const Mesh& original = scene.meshes[i];
    Mesh chosen = original, canonical = original;
    const HemisphereStats with = make_hemisphere_consistent(chosen);
    const HemisphereStats without = make_hemisphere_consistent(canonical, {.choose_signs = false});
    EXPECT_EQ(test::triangles_with_negative_corner_pairs(chosen), 0u) << original.name;
    EXPECT_EQ(test::triangles_with_negative_corner_pairs(canonical), 0u) << original.name;
    EXPECT_TRUE(same_boundary(original, chosen)) << original.name;
    EXPECT_LE(with.added_faces(), 2 * with.odd_triangles) << original.name;
    v_before += with.vertices_before, v_after += with.vertices_after,
        v_after_plain += without.vertices_after;
    f_before += with.faces_before, f_after += with.faces_after,
        f_after_plain += without.faces_after;
    odd += with.odd_triangles;
    negative_plain += without.faces_before - without.triangles_by_negative_pairs[0];
    normal_error =
        std::max(normal_error, report.primitives[i].tangent_frames.max_normal_error_degrees);
    tangent_error =
        std::max(tangent_error, report.primitives[i].tangent_frames.max_tangent_error_degrees);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto percent = [](size_t after, size_t before) {
    return 100.0 * (double(after) / double(before) - 1.0);
  };
  std::printf(
      "%-28s verts %6zu -> %6zu (%+.2f%%; w>=0: %+.2f%%)  faces %6zu -> %6zu (%+.3f%%; w>=0: "
      "%+.3f%%)  "
      "odd %4zu  w>=0 negative %5.1f%%  frame err N %.4f T %.2f deg  %.0f tri/s\n",
      file.filename().string().c_str(), v_before, v_after, percent(v_after, v_before),
      percent(v_after_plain, v_before), f_before, f_after, percent(f_after, f_before),
      percent(f_after_plain, f_before), odd, 100.0 * double(negative_plain) / double(f_before),
      double(normal_error), double(tangent_error), double(f_before) / seconds);
  // The frame keeps the file's normal exactly (up to float rounding).
  EXPECT_LT(normal_error, 1e-3f) << file;
}

std::string model_name(const ::testing::TestParamInfo<std::filesystem::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (!isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// Without the models this suite instantiates nothing; AssetsArePresent then fails or skips by the
// rule of assets.h (fails where the assets folder exists).
INSTANTIATE_TEST_SUITE_P(SharedAssets, AssetModel,
                         ::testing::ValuesIn(test::drawable_asset_models()), model_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(AssetModel);

TEST(GltfImport, AssetsArePresent) {
  const auto models = test::asset_models();
  VERSOR_REQUIRE_MODELS(models);
  EXPECT_GE(models.size(), 43u);
}

TEST(GltfImport, MissingFileIsNamed) {
  EXPECT_EQ(test::error_message([] { import_gltf("/nonexistent/model.gltf"); }),
            "/nonexistent/model.gltf: no such file");
}

}  // namespace
}  // namespace versor
