// Every shared model as gltfpack writes it, with its default options (KHR_mesh_quantization:
// positions, normals, tangents and UVs as integers, dequantized by node and texture transforms)
// and with -cc (EXT_meshopt_compression on top, with a fallback buffer that holds no data): the
// picture must match the unpacked original's, seen through the original's camera, in the
// forward and the deferred pipeline. The oracle is the original file; gltfpack is an independent
// writer of the formats.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "assets.h"
#include "coverage.h"
#include "gltf_files.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

namespace fs = std::filesystem;
using test::gltfpack;

// Quantization moves vertices by up to half a step of a 14-bit (positions), 8-bit (normals and
// tangents) or 12-bit (UVs) grid, and -cc stores normals with fewer bits still: edges and
// highlights shift by a fraction of a pixel. Measured worst at 320x240 over the comparable shared
// models: 0.64% of the pixels over 5/255 (LightsPunctualLamp -cc, deferred).
constexpr image_metric::Tolerance kPackedAgreement{5, 0.0075};

// gltfpack 0.18 (Debian 12) cannot read EXT_mesh_gpu_instancing files.
bool gltfpack_refuses(const fs::path& model) {
  return model.stem() == "SimpleInstancing";
}

fs::path packed_path(const fs::path& model, const char* form) {
  const fs::path dir = fs::path(VERSOR_TEST_OUTPUT_DIR) / "packed";
  fs::create_directories(dir);
  return dir / (model.stem().string() + "." + form + ".glb");
}

// The JSON of a .gltf file or of a .glb file's JSON chunk.
nlohmann::json gltf_json(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.rfind("glTF", 0) != 0) return nlohmann::json::parse(bytes);
  uint32_t length = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, length));
}

std::set<std::string> extensions_used(const fs::path& file) {
  const nlohmann::json j = gltf_json(file);
  std::set<std::string> used;
  if (j.contains("extensionsUsed"))
    for (const auto& e : j["extensionsUsed"]) used.insert(e.get<std::string>());
  return used;
}

// Why the packed picture cannot be held to the original's, if it cannot: each reason is checked
// on the files, not assumed from a model's name. Empty when the pictures must agree.
std::string not_comparable(const fs::path& model, const ImportReport& original_report,
                           const fs::path& packed_file, const Scene& original,
                           const Scene& packed) {
  // A node with non-uniform scale is approximated by a spatial in the original (and reported);
  // gltfpack bakes the scale into the vertices, so the packed file draws it exactly.
  for (const TransformIssue& t : original_report.transforms) {
    if (t.approximated)
      return "the original's node '" + t.node +
             "' has non-uniform scale, approximated by a spatial; gltfpack bakes it into the "
             "vertices";
  }
  // gltfpack 0.18 leaves out extensions it does not know (KHR_materials_anisotropy).
  const std::set<std::string> packed_extensions = extensions_used(packed_file);
  for (const std::string& e : extensions_used(model)) {
    if (!packed_extensions.count(e)) return "gltfpack left out " + e;
  }
  // gltfpack 0.18 keeps the nodes of the first scene only; a file whose default scene is
  // another comes out with that scene empty.
  if (packed.instances.empty() && !original.instances.empty())
    return "gltfpack emptied the default scene";
  return "";
}

class PackedModel : public test::GpuTest, public ::testing::WithParamInterface<fs::path> {};

TEST_P(PackedModel, DrawsAsTheOriginal) {
  const fs::path model = GetParam();
  if (gltfpack_refuses(model)) {
    EXPECT_NE(gltfpack(model, packed_path(model, "q"), ""), 0)
        << "gltfpack reads " << model << " now: take it off gltfpack_refuses";
    return;
  }
  ImportReport original_report;
  const Scene original = test::load_framed(model, {}, &original_report);
  OffscreenRenderer renderer(context(), {320, 240});
  GpuScene original_gpu(context(), original);
  for (const auto& [form, options] : {std::pair{"q", ""}, std::pair{"cc", "-cc"}}) {
    const fs::path packed_file = packed_path(model, form);
    ASSERT_EQ(gltfpack(model, packed_file, options), 0) << "gltfpack " << options << " " << model;
    Scene packed = import_gltf(packed_file);
    packed.camera = original.camera;  // the same view, whatever gltfpack did to the bounds
    if (const std::string why =
            not_comparable(model, original_report, packed_file, original, packed);
        !why.empty()) {
      std::printf("%-28s gltfpack %-3s not compared: %s\n", model.filename().string().c_str(),
                  options, why.c_str());
      continue;
    }
    GpuScene packed_gpu(context(), packed);
    for (LightingPath lighting : {LightingPath::forward, LightingPath::deferred}) {
      const auto expected =
          renderer.render(original_gpu, original, nullptr, TangentPath::quat, lighting);
      const auto actual = renderer.render(packed_gpu, packed, nullptr, TangentPath::quat, lighting);
      EXPECT_GT(test::covered_fraction(actual), test::kMinimumCoverage) << packed_file << ": blank";
      const auto c = image_metric::compare(expected, actual, kPackedAgreement);
      std::printf("%-28s gltfpack %-3s %-8s vs original: %s\n", model.filename().string().c_str(),
                  options, lighting == LightingPath::forward ? "forward" : "deferred",
                  c.summary(kPackedAgreement).c_str());
      EXPECT_TRUE(c.passed) << packed_file << " " << int(lighting) << ": "
                            << c.summary(kPackedAgreement);
    }
  }
}

std::string model_name(const ::testing::TestParamInfo<fs::path>& info) {
  std::string name = info.param.stem().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// Without the models this suite instantiates nothing; GltfImport.AssetsArePresent then fails or
// skips by the rule of assets.h.
INSTANTIATE_TEST_SUITE_P(SharedAssets, PackedModel,
                         ::testing::ValuesIn(test::drawable_asset_models()), model_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PackedModel);

}  // namespace
}  // namespace versor::render

namespace versor::render {
namespace {

// KHR_draco_mesh_compression: the Draco-compressed 2CylinderEngine of assimp-testmodels against
// its uncompressed .glb beside it (Draco quantizes positions to 14 bits and normals to 10 by
// default), same camera, forward and deferred.
using DracoModelTest = test::GpuTest;

TEST_F(DracoModelTest, DrawsAsItsUncompressedOriginal) {
  const fs::path draco = "/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf";
  const fs::path plain =
      "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  ASSERT_TRUE(fs::exists(draco) && fs::exists(plain)) << "assimp-testmodels is not installed";
  const Scene original = test::load_framed(plain);
  Scene compressed = import_gltf(draco);
  compressed.camera = original.camera;
  OffscreenRenderer renderer(context(), {320, 240});
  GpuScene original_gpu(context(), original), compressed_gpu(context(), compressed);
  for (LightingPath lighting : {LightingPath::forward, LightingPath::deferred}) {
    const auto expected =
        renderer.render(original_gpu, original, nullptr, TangentPath::quat, lighting);
    const auto actual =
        renderer.render(compressed_gpu, compressed, nullptr, TangentPath::quat, lighting);
    EXPECT_GT(test::covered_fraction(actual), 0.1);
    const auto c = image_metric::compare(expected, actual, kPackedAgreement);
    std::printf("2CylinderEngine Draco %-8s vs .glb: %s\n",
                lighting == LightingPath::forward ? "forward" : "deferred",
                c.summary(kPackedAgreement).c_str());
    EXPECT_TRUE(c.passed) << c.summary(kPackedAgreement);
  }
}

}  // namespace
}  // namespace versor::render
