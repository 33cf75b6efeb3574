// How close the generated tangents come to the tangents the files supply (which their tools made
// with MikkTSpace): for every shared model that has TANGENT, tangents are generated from its
// normals and UVs and compared vertex by vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "assets.h"
#include "versor/geometry/tangent_generation.h"
#include "versor/scene/gltf_import.h"

namespace versor {
namespace {

TEST(MikkTSpaceAgreement, GeneratedTangentsMatchSuppliedOnes) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  size_t models_with_tangents = 0;
  for (const auto& file : models) {
    ImportOptions options;
    options.hemisphere = false;
    options.decode_images = false;
    ImportReport report;
    const Scene scene = import_gltf(file, options, &report);
    std::vector<float> angles;
    size_t same_handedness = 0;
    for (size_t p = 0; p < report.primitives.size(); ++p) {
      if (report.primitives[p].tangent_frames.source != TangentSource::supplied_tangents) continue;
      const Mesh& mesh = scene.meshes[p];
      std::vector<vec3> normals;
      for (const TangentFrame& f : mesh.tangent_frames) normals.push_back(f.normal());
      // Tangents follow the UV set of the normal map. MultiUVTest has no normal map and its
      // exporter made the tangents from TEXCOORD_1 (checked by hand: dP/du of TEXCOORD_0 differs
      // on four of six faces, of TEXCOORD_1 on none), so it is compared on that set.
      bool second_set = file.filename() == "MultiUVTest.glb";
      for (const Instance& instance : scene.instances) {
        if (instance.mesh == p && scene.materials[instance.material].normal_texture.uv_set == 1)
          second_set = true;
      }
      const std::vector<vec2>& uvs =
          second_set && !mesh.uv_sets[1].empty() ? mesh.uv_sets[1] : mesh.uv_sets[0];
      const GeneratedTangents generated =
          generate_tangents(mesh.positions, normals, uvs, mesh.indices);
      for (size_t v = 0; v < generated.tangents.size(); ++v) {
        const TangentFrame& supplied = mesh.tangent_frames[generated.source_vertex[v]];
        const vec3 t = vec3(generated.tangents[v]);
        angles.push_back(
            glm::degrees(std::acos(glm::clamp(glm::dot(t, supplied.tangent()), -1.0f, 1.0f))));
        same_handedness += generated.tangents[v].w == supplied.handedness;
      }
    }
    if (angles.empty()) continue;
    ++models_with_tangents;
    std::sort(angles.begin(), angles.end());
    const float median = angles[angles.size() / 2];
    const float p95 = angles[angles.size() * 95 / 100];
    const double agreement = double(same_handedness) / double(angles.size());
    std::printf(
        "%-28s %6zu vertices: tangent angle median %.3f, 95th percentile %.2f, max %.1f degrees; "
        "handedness agrees on %.2f%%\n",
        file.filename().string().c_str(), angles.size(), double(median), double(p95),
        double(angles.back()), 100.0 * agreement);
    EXPECT_LT(median, 1.0f) << file;
    const std::string name = file.filename().string();
    bool normal_map = false;
    for (const Material& m : scene.materials) normal_map |= m.normal_texture.texture >= 0;
    if (name == "Suzanne.gltf" || name == "TwoSidedPlane.gltf" ||
        name == "AnimatedMorphCube.gltf") {
      // These files store TANGENT.w with the opposite sign on every vertex (their tangents
      // agree): their exporters (VKTS, Unity's glTF tools) follow the v-up convention, not
      // glTF's. What matters is that we differ consistently.
      EXPECT_LT(agreement, 0.01) << file;
    } else if (!normal_map) {
      // VertexColorTest: tangents with no normal map to serve, some faces' turned half round;
      // nothing in the file depends on them, so they are reported, not held to agreement.
      std::printf("%28s (no normal map: handedness not compared)\n", "");
    } else {
      EXPECT_GT(agreement, 0.97) << file;
    }
  }
  EXPECT_GE(models_with_tangents, 5u);
}

}  // namespace
}  // namespace versor
