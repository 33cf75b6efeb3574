// The decoders of the files optimizers write: sparse accessors against a reading of the file's
// bytes done here, and damaged meshopt, Draco and sparse data refused with a message that names
// the file and the damaged part (never read out of bounds: the mutation campaign runs the same
// decoders under the sanitizers).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <nlohmann/json.hpp>

#include "assets.h"
#include "gltf_files.h"
#include "versor/error.h"
#include "versor/scene/gltf_import.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::gltfpack;
using test::import_error;

fs::path work_dir(const std::string& name) {
  const fs::path dir = fs::path(VERSOR_TEST_OUTPUT_DIR) / "compression" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<unsigned char> read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const fs::path& file, const std::vector<unsigned char>& bytes) {
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

// A copy of a .gltf file (and its .bin) in `dir`, with its JSON and binary edited.
struct EditableGltf {
  fs::path file, bin;
  json gltf;
  std::vector<unsigned char> bytes;

  EditableGltf(const fs::path& source, const fs::path& dir) {
    std::ifstream in(source);
    gltf = json::parse(in);
    const std::string uri = gltf["buffers"][0]["uri"];
    bytes = read_bytes(source.parent_path() / uri);
    file = dir / source.filename();
    bin = dir / uri;
  }
  // Writes the edited copy; returns the import's error message ("accepted" if none).
  std::string import_edited(const std::function<void(json&, std::vector<unsigned char>&)>& edit) {
    json g = gltf;
    std::vector<unsigned char> b = bytes;
    edit(g, b);
    std::ofstream(file) << g.dump();
    write_bytes(bin, b);
    return import_error(file);
  }
};

void expect_refusal(const std::string& message, const fs::path& file,
                    std::initializer_list<const char*> parts) {
  EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
  for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

// ---- sparse accessors ----

// The positions SimpleSparseAccessor describes, read here from its bytes as glTF section 3.6.2.3
// says: the base view's 14 positions, then the 3 listed ones replaced.
std::vector<glm::vec3> sparse_positions_by_hand(const fs::path& file) {
  std::ifstream in(file);
  const json g = json::parse(in);
  const std::vector<unsigned char> bin =
      read_bytes(file.parent_path() / "SimpleSparseAccessor.bin");
  const json& a = g["accessors"][1];
  const auto view_start = [&](int view) { return size_t(g["bufferViews"][view]["byteOffset"]); };
  std::vector<glm::vec3> positions(a["count"].get<size_t>());
  std::memcpy(positions.data(), bin.data() + view_start(a["bufferView"]), positions.size() * 12);
  for (size_t i = 0; i < a["sparse"]["count"].get<size_t>(); ++i) {
    uint16_t index;
    std::memcpy(&index, bin.data() + view_start(a["sparse"]["indices"]["bufferView"]) + 2 * i, 2);
    std::memcpy(&positions[index],
                bin.data() + view_start(a["sparse"]["values"]["bufferView"]) + 12 * i, 12);
  }
  return positions;
}

TEST(GltfSparse, SimpleSparseAccessorHasTheReplacedPositions) {
  const fs::path file = test::asset_model("SimpleSparseAccessor/SimpleSparseAccessor.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const std::vector<glm::vec3> expected = sparse_positions_by_hand(file);
  const Scene scene = import_gltf(file);
  ASSERT_EQ(scene.meshes.size(), 1u);
  // The file has no normals, so its vertices are split per face for flat normals: the same
  // positions, as a set.
  const auto key = [](const glm::vec3& p) { return std::tuple(p.x, p.y, p.z); };
  std::set<std::tuple<float, float, float>> want, got;
  for (const glm::vec3& p : expected) want.insert(key(p));
  for (const glm::vec3& p : scene.meshes[0].positions) got.insert(key(p));
  EXPECT_EQ(got, want);
  // The replacement is drawn at all: the base positions alone would be a flat strip (y <= 1).
  float highest = 0.0f;
  for (const glm::vec3& p : scene.meshes[0].positions) highest = std::max(highest, p.y);
  EXPECT_EQ(highest, 4.0f);
}

TEST(GltfSparse, DamagedSparseDataIsRefused) {
  const fs::path source = test::asset_model("SimpleSparseAccessor/SimpleSparseAccessor.gltf");
  VERSOR_REQUIRE_MODEL(source);
  EditableGltf copy(source, work_dir("sparse"));
  const auto sparse = [](json& g) -> json& { return g["accessors"][1]["sparse"]; };
  expect_refusal(copy.import_edited([&](json& g, auto&) { sparse(g)["count"] = 15; }), copy.file,
                 {"POSITION (accessor 1)", "sparse count 15 is not between 1 and"});
  expect_refusal(
      copy.import_edited([&](json& g, auto&) { sparse(g)["indices"]["componentType"] = 5126; }),
      copy.file, {"sparse indices have component type 5126"});
  expect_refusal(copy.import_edited([&](json& g, auto&) { sparse(g)["values"]["bufferView"] = 9; }),
                 copy.file, {"sparse values", "buffer view 9, which does not exist"});
  // An index past the accessor's 14 elements, written into the file's bytes.
  const size_t indices_at = copy.gltf["bufferViews"][2]["byteOffset"];
  expect_refusal(
      copy.import_edited([&](json&, std::vector<unsigned char>& b) { b[indices_at] = 200; }),
      copy.file, {"sparse index 200 is past the accessor's 14 elements"});
  // The same index twice.
  expect_refusal(copy.import_edited([&](json&, std::vector<unsigned char>& b) {
    b[indices_at + 2] = b[indices_at];
    b[indices_at + 3] = b[indices_at + 1];
  }),
                 copy.file, {"sparse indices are not strictly increasing"});
}

// ---- EXT_meshopt_compression ----

TEST(GltfMeshopt, DamagedStreamsAreRefused) {
  const fs::path model = test::asset_model("BoxTextured/BoxTextured.glb");
  VERSOR_REQUIRE_MODEL(model);
  const fs::path packed_dir = work_dir("meshopt-source");
  ASSERT_EQ(gltfpack(model, packed_dir / "Box.gltf", "-cc"), 0);
  EditableGltf copy(packed_dir / "Box.gltf", work_dir("meshopt"));
  EXPECT_EQ(copy.import_edited([](json&, auto&) {}), "accepted");
  // The first compressed vertex stream and the index stream.
  int vertex_view = -1, index_view = -1;
  for (size_t v = 0; v < copy.gltf["bufferViews"].size(); ++v) {
    const json& view = copy.gltf["bufferViews"][v];
    if (!view.contains("extensions")) continue;
    const std::string mode = view["extensions"]["EXT_meshopt_compression"]["mode"];
    if (mode == "ATTRIBUTES" && vertex_view < 0) vertex_view = int(v);
    if (mode == "TRIANGLES" && index_view < 0) index_view = int(v);
  }
  ASSERT_GE(vertex_view, 0);
  ASSERT_GE(index_view, 0);
  const std::string vertex_where = "buffer view " + std::to_string(vertex_view);
  const auto ext = [](json& g, int view) -> json& {
    return g["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
  };
  const size_t vertex_stream_at = ext(copy.gltf, vertex_view).value("byteOffset", 0);
  const size_t index_stream_at = ext(copy.gltf, index_view).value("byteOffset", 0);

  expect_refusal(copy.import_edited([&](json& g, auto&) { ext(g, vertex_view)["byteLength"] = 3; }),
                 copy.file, {vertex_where.c_str(), "the ATTRIBUTES stream is damaged"});
  expect_refusal(copy.import_edited([&](json& g, auto&) { ext(g, index_view)["byteLength"] = 2; }),
                 copy.file, {"the TRIANGLES stream is damaged"});
  expect_refusal(
      copy.import_edited([&](json& g, auto&) { ext(g, vertex_view)["byteOffset"] = 1 << 30; }),
      copy.file, {vertex_where.c_str(), "lie outside buffer 0"});
  expect_refusal(
      copy.import_edited([&](json& g, auto&) { ext(g, vertex_view)["count"] = 1 << 30; }),
      copy.file, {vertex_where.c_str(), "cannot come from a", "the stream is damaged"});
  expect_refusal(copy.import_edited([&](json& g, auto&) { ext(g, vertex_view)["mode"] = "MESH"; }),
                 copy.file, {"mode 'MESH' is not ATTRIBUTES, TRIANGLES or INDICES"});
  expect_refusal(copy.import_edited([&](json& g, auto&) { ext(g, vertex_view)["byteStride"] = 6; }),
                 copy.file, {"byteStride 6 is not a multiple of 4"});
  expect_refusal(
      copy.import_edited([&](json& g, auto&) { ext(g, vertex_view)["filter"] = "WAVELET"; }),
      copy.file, {"filter 'WAVELET' is not"});
  expect_refusal(copy.import_edited([&](json& g, auto&) {
    ext(g, vertex_view)["filter"] = "QUATERNION";
    ext(g, vertex_view)["byteStride"] = 12;
  }),
                 copy.file, {"filter QUATERNION needs byteStride 8"});
  // The streams' header bytes damaged.
  expect_refusal(
      copy.import_edited([&](json&, std::vector<unsigned char>& b) { b[vertex_stream_at] = 0x17; }),
      copy.file, {vertex_where.c_str(), "the ATTRIBUTES stream is damaged"});
  expect_refusal(
      copy.import_edited([&](json&, std::vector<unsigned char>& b) { b[index_stream_at] = 0x17; }),
      copy.file, {"the TRIANGLES stream is damaged"});
  // KHR_meshopt_compression's vertex codec version 1 needs a newer meshoptimizer: said so.
  expect_refusal(copy.import_edited([&](json& g, std::vector<unsigned char>& b) {
    json& view = g["bufferViews"][vertex_view];
    view["extensions"]["KHR_meshopt_compression"] = view["extensions"]["EXT_meshopt_compression"];
    view["extensions"].erase("EXT_meshopt_compression");
    b[vertex_stream_at] = 0xa1;
  }),
                 copy.file, {"KHR_meshopt_compression", "vertex stream version 1 needs a newer"});
  // A view of the fallback buffer that is not compressed would read bytes that are not there.
  expect_refusal(copy.import_edited(
                     [&](json& g, auto&) { g["bufferViews"][vertex_view].erase("extensions"); }),
                 copy.file, {vertex_where.c_str(), "fallback buffer that holds no data"});
}

// ---- KHR_draco_mesh_compression ----

TEST(GltfDraco, DamagedStreamsAreRefused) {
  const fs::path source = "/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf";
  ASSERT_TRUE(fs::exists(source)) << "assimp-testmodels is not installed (tools/setup.sh)";
  EditableGltf copy(source, work_dir("draco"));
  const auto ext = [](json& g) -> json& {
    return g["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
  };
  const int view = ext(copy.gltf)["bufferView"];
  const size_t stream_at = copy.gltf["bufferViews"][view].value("byteOffset", 0);
  expect_refusal(
      copy.import_edited([&](json& g, auto&) { g["bufferViews"][view]["byteLength"] = 40; }),
      copy.file, {"primitive 0: the Draco stream is damaged"});
  expect_refusal(copy.import_edited([&](json&, std::vector<unsigned char>& b) {
    std::memcpy(b.data() + stream_at, "DRACX", 5);
  }),
                 copy.file, {"primitive 0: the Draco stream is damaged"});
  expect_refusal(copy.import_edited([&](json& g, auto&) { ext(g)["attributes"]["NORMAL"] = 99; }),
                 copy.file, {"NORMAL: the Draco stream has no attribute 99"});
  expect_refusal(copy.import_edited([&](json& g, auto&) { ext(g)["bufferView"] = 9999; }),
                 copy.file, {"Draco buffer view 9999 does not exist"});
  expect_refusal(copy.import_edited([&](json& g, auto&) {
    const int position = g["meshes"][0]["primitives"][0]["attributes"]["POSITION"];
    g["accessors"][position]["count"] = 7;
  }),
                 copy.file, {"POSITION: the accessor has 7 elements, the Draco stream"});
}

}  // namespace
}  // namespace versor
