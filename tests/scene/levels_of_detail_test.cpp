// Levels of detail in a scene (versor/scene/levels_of_detail.h): every drawn rigid mesh gets its
// chain as meshes of the scene, each level hemisphere-consistent (0 triangles with a negative
// quaternion pair) with its handedness bits kept; skinned meshes get none; the .vsr file keeps
// them; validation refuses levels that name no mesh, the mesh itself, a skinned mesh, or errors
// out of order.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "assets.h"
#include "refusal.h"
#include "versor/error.h"
#include "versor/geometry/hemisphere.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/levels_of_detail.h"
#include "versor/scene/vsr_format.h"

namespace versor {
namespace {

TEST(LevelsOfDetail, EveryDrawnRigidMeshGetsConsistentLevelsThatTheVsrFileKeeps) {
  const auto file = test::asset_model("Avocado/Avocado.gltf");
  VERSOR_REQUIRE_MODEL(file);
  ImportOptions options;
  options.decode_images = false;  // as versor-convert reads files
  for (Scene scene : {make_default_scene(), import_gltf(file, options)}) {
    const size_t meshes = scene.meshes.size();
    const LevelsOfDetailReport report = add_levels_of_detail(scene);
    EXPECT_GT(report.levels, 0u) << scene.name;
    EXPECT_LT(report.level_triangles, report.triangles) << scene.name;
    EXPECT_EQ(scene.meshes.size(), meshes + report.levels);
    EXPECT_EQ(test::refusal(scene), "accepted");
    for (size_t m = 0; m < meshes; ++m) {
      float before = 0.0f;
      size_t triangles = scene.meshes[m].triangle_count();
      for (const MeshLevel& level : scene.levels_of_detail[m]) {
        const Mesh& mesh = scene.meshes[level.mesh];
        EXPECT_EQ(count_inconsistent_triangles(mesh), 0u) << mesh.name;
        EXPECT_LT(mesh.triangle_count(), triangles) << mesh.name;
        EXPECT_GE(level.error, before) << mesh.name;
        for (const TangentFrame& f : mesh.tangent_frames)
          ASSERT_TRUE(f.handedness == 1.0f || f.handedness == -1.0f) << mesh.name;
        triangles = mesh.triangle_count();
        before = level.error;
      }
    }
    const Scene back = decode_vsr(encode_vsr(scene), "levels.vsr");
    ASSERT_EQ(back.levels_of_detail.size(), scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
      const std::vector<MeshLevel>& a = scene.levels_of_detail[m];
      const std::vector<MeshLevel>& b = back.levels_of_detail[m];
      ASSERT_EQ(a.size(), b.size()) << m;
      for (size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].mesh, b[k].mesh);
        EXPECT_EQ(a[k].error, b[k].error);
        EXPECT_EQ(back.meshes[b[k].mesh].triangle_count(),
                  scene.meshes[a[k].mesh].triangle_count());
      }
    }
    // Made once: a second call adds nothing.
    EXPECT_EQ(add_levels_of_detail(scene).levels, 0u);
  }
}

TEST(LevelsOfDetail, SkinnedMeshesGetNone) {
  Scene tube = make_skinned_tube_scene(16, 8, 3);
  EXPECT_EQ(add_levels_of_detail(tube).levels, 0u);
}

TEST(LevelsOfDetail, LevelsThatCannotBeDrawnAreRefused) {
  Scene good = make_default_scene();
  add_levels_of_detail(good);
  size_t with = 0;
  while (good.levels_of_detail[with].empty()) ++with;
  const struct {
    const char* expected;
    void (*apply)(Scene&, size_t);
  } damages[] = {
      {"out of range", [](Scene& s, size_t m) { s.levels_of_detail[m][0].mesh = 9999; }},
      {"the mesh itself", [](Scene& s, size_t m) { s.levels_of_detail[m][0].mesh = uint32_t(m); }},
      {"not finite", [](Scene& s, size_t m) { s.levels_of_detail[m][0].error = NAN; }},
      {"smaller than the level before",
       [](Scene& s, size_t m) {
         s.levels_of_detail[m].push_back(s.levels_of_detail[m][0]);
         s.levels_of_detail[m].back().error = -1.0f;
       }},
      {"lists of levels of detail",
       [](Scene& s, size_t) { s.levels_of_detail.resize(s.meshes.size() + 1); }},
  };
  for (const auto& d : damages) {
    Scene bad = good;
    d.apply(bad, with);
    const std::string message = test::refusal(bad);
    EXPECT_NE(message.find(d.expected), std::string::npos) << d.expected << " <- " << message;
    // A .vsr file holds one list per mesh, so the last damage cannot be written.
    if (bad.levels_of_detail.size() == bad.meshes.size()) {
      EXPECT_THROW(decode_vsr(encode_vsr(bad), "damaged.vsr"), Error) << d.expected;
    }
  }
}

}  // namespace
}  // namespace versor
