// Malformed glTF files: each must give a versor::Error that names the file and the problem, never
// a crash, a hang or a silently wrong scene. The files are the Debian package assimp-testmodels'
// (set ASSIMP_GLTF_MODELS to use another copy) and damaged copies of the shared assets.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <tuple>

#include "assets.h"
#include "gltf_files.h"
#include "hemisphere_oracle.h"
#include "versor/error.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/mesh_topology.h"
#include "versor/math/compact_frame.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/vsr_format.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using test::import_error;

fs::path assimp_models() {
  if (const char* env = std::getenv("ASSIMP_GLTF_MODELS")) return env;
  return "/usr/share/assimp/models/glTF2";
}

struct BadFile {
  const char* path;
  const char* message;  // what the error must say, after the file's path
};

TEST(GltfBadInput, AssimpMalformedModelsAreRefusedWithTheReason) {
  ASSERT_TRUE(fs::is_directory(assimp_models()))
      << "assimp-testmodels is not installed (tools/setup.sh installs it)";
  const BadFile files[] = {
      {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb",
       "mesh 'Mesh' primitive 0: NORMAL 0 has zero length"},
      {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf",
       "requires the extension KHR_technique_webgl"},
      {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "POSITION: element 0 is not finite"},
      {"IncorrectVertexArrays/Cube.gltf",
       "/bufferViews/2 runs past the end of buffer 0 (504 + 432 > 514 bytes)"},
      {"IndexOutOfRange/AllIndicesOutOfRange.gltf",
       "index 0 is 65535, out of range for 24 vertices"},
      {"IndexOutOfRange/IndexOutOfRange.gltf", "out of range for 24 vertices"},
      {"MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
      {"RecursiveNodes/RecursiveNodes.gltf",
       "node 0 is its own ancestor (the hierarchy has a cycle)"},
      {"issue_3269/texcoord_crash.gltf",
       "mesh 'TopRightMesh' primitive 0: material 4's base colour texture samples TEXCOORD_0, "
       "which the primitive does not have"},
      {"SchemaFailures/sceneWrongType.gltf", "/scene must be a non-negative integer"},
      {"TestNoRootNode/NoScene.gltf", "\"scene\" is 0, but the file has no scenes"},
      {"wrongTypes/badArray.gltf", "/meshes/0/primitives is an object, expected an array"},
      {"wrongTypes/badExtension.gltf", "KHR_texture_transform is a string, expected an object"},
      {"wrongTypes/badNumber.gltf",
       "/materials/0/normalTexture/scale is a string, expected a number"},
      {"wrongTypes/badObject.gltf",
       "/materials/0/pbrMetallicRoughness is an array, expected an object"},
      {"wrongTypes/badString.gltf", "/scenes/0/name is a number, expected a string"},
      {"wrongTypes/badUint.gltf", "baseColorTexture/index must be a non-negative integer"},
  };
  for (const BadFile& bad : files) {
    const fs::path file = assimp_models() / bad.path;
    const std::string message = import_error(file);
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(bad.message), std::string::npos) << bad.path << ": " << message;
  }
}

TEST(GltfBadInput, AssimpGoodModelsImportAndPassThePipelineChecks) {
  ASSERT_TRUE(fs::is_directory(assimp_models()))
      << "assimp-testmodels is not installed (tools/setup.sh installs it)";
  for (const char* good :
       {"BoxTextured-glTF/BoxTextured.gltf", "BoxTextured-glTF-Binary/BoxTextured.glb",
        "BoxTextured-glTF-Embedded/BoxTextured.gltf",
        "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "draco/2CylinderEngine.gltf",
        "simple_skin/simple_skin.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_00.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_01.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_02.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_03.gltf",
        "cameras/Cameras.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_04.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf",
        "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf"}) {
    const fs::path file = assimp_models() / good;
    ASSERT_EQ(import_error(file), "accepted") << good;
    // The same checks as for the shared models: hemisphere property, no new boundary edges,
    // and a .vsr round trip that keeps every frame bit for bit.
    ImportOptions plain;
    plain.hemisphere = false;
    plain.decode_images = false;
    const Scene raw = import_gltf(file, plain);
    for (const Mesh& mesh : raw.meshes) {
      Mesh processed = mesh;
      const HemisphereStats stats = make_hemisphere_consistent(processed);
      EXPECT_EQ(test::triangles_with_negative_corner_pairs(processed), 0u)
          << good << " " << mesh.name;
      EXPECT_TRUE(same_boundary(mesh, processed)) << good << " " << mesh.name;
      EXPECT_LE(stats.added_faces(), 2 * stats.odd_triangles) << good << " " << mesh.name;
    }
    const Scene scene = import_gltf(file, test::images_left_encoded());
    // A float .vsr gives the frames back bit for bit; a compact one within its encoding's bound
    // and with the sign the preprocessing chose.
    const Scene back = decode_vsr(encode_vsr(scene, VertexFormat::float32), file.string());
    const Scene compact = decode_vsr(encode_vsr(scene), file.string());
    ASSERT_EQ(back.meshes.size(), scene.meshes.size()) << good;
    ASSERT_EQ(compact.meshes.size(), scene.meshes.size()) << good;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
      ASSERT_EQ(back.meshes[m].tangent_frames.size(), scene.meshes[m].tangent_frames.size());
      ASSERT_EQ(compact.meshes[m].tangent_frames.size(), scene.meshes[m].tangent_frames.size());
      for (size_t v = 0; v < scene.meshes[m].tangent_frames.size(); ++v) {
        const quat q = scene.meshes[m].tangent_frames[v].rotation;
        EXPECT_EQ(back.meshes[m].tangent_frames[v].rotation, q);
        const FrameAngleError e = frame_angle_error(q, compact.meshes[m].tangent_frames[v].rotation);
        EXPECT_LE(std::max(e.normal_degrees, e.tangent_degrees), 0.15) << good;
        EXPECT_GT(glm::dot(compact.meshes[m].tangent_frames[v].rotation, q), 0.0f) << good;
      }
      EXPECT_EQ(back.meshes[m].indices, scene.meshes[m].indices);
      EXPECT_EQ(compact.meshes[m].indices, scene.meshes[m].indices);
    }
  }
}

// A folder of its own under the temp directory, removed at the end.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("versor-bad-input-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

void write(const fs::path& file, const std::vector<char>& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), std::streamsize(bytes.size()));
}

std::vector<char> read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(GltfBadInput, TruncatedAndBitFlippedGlbFilesNeverCrash) {
  std::vector<fs::path> glbs;
  for (const fs::path& model : test::asset_models()) {
    if (model.extension() == ".glb") glbs.push_back(model);
  }
  VERSOR_REQUIRE_MODELS(glbs);
  Scratch scratch;
  std::mt19937 random(7);
  size_t refused = 0, accepted = 0;
  for (const fs::path& model : glbs) {
    const std::vector<char> good = read(model);
    for (int trial = 0; trial < 12; ++trial) {
      std::vector<char> bad = good;
      if (trial < 6) {
        bad.resize(size_t(std::uniform_int_distribution<size_t>(0, good.size() - 1)(random)));
      } else {
        for (int flips = 0; flips < 1 + trial; ++flips) {
          bad[std::uniform_int_distribution<size_t>(0, bad.size() - 1)(random)] ^=
              char(1 << (flips % 8));
        }
      }
      const fs::path file = scratch.dir / ("damaged-" + std::to_string(trial) + ".glb");
      write(file, bad);
      const std::string message = import_error(file);
      if (message == "accepted") {
        ++accepted;  // a flip inside vertex data can leave a valid file
      } else {
        ++refused;
        EXPECT_EQ(message.rfind(file.string(), 0), 0u) << message;
      }
    }
  }
  EXPECT_GT(refused, glbs.size() * 6);  // every truncation at least
  std::printf("damaged .glb copies: %zu refused with a message, %zu still valid\n", refused,
              accepted);
}

TEST(GltfBadInput, UrisOutsideTheAssetFolderAreRefused) {
  Scratch scratch;
  fs::create_directories(scratch.dir / "asset");
  write(scratch.dir / "secret.bin", std::vector<char>(36, 0));
  for (const std::string& uri :
       std::vector<std::string>{"../secret.bin", (scratch.dir / "secret.bin").string()}) {
    const std::string gltf =
        R"({"asset":{"version":"2.0"},"buffers":[{"uri":")" + uri + R"(","byteLength":36}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    const fs::path file = scratch.dir / "asset" / "escape.gltf";
    write(file, std::vector<char>(gltf.begin(), gltf.end()));
    const std::string message = import_error(file);
    EXPECT_NE(message.find("refusing a URI outside the asset's folder"), std::string::npos)
        << uri << ": " << message;
  }
}

TEST(GltfBadInput, ImageBufferViewsPastTheirBufferAreRefused) {
  // Found in review: tinygltf hands an image's buffer-view bytes to the decoder unchecked.
  Scratch scratch;
  for (const char* declared : {"4", "200000"}) {
    const std::string gltf =
        std::string(R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":)") + declared +
        R"(,"uri":"data:application/octet-stream;base64,YWJjZA=="}],
      "bufferViews":[{"buffer":0,"byteLength":200000}],"images":[{"bufferView":0,"mimeType":"image/png"}],
      "textures":[{"source":0}],"scenes":[{"nodes":[]}]})";
    const fs::path file = scratch.dir / "image-view.gltf";
    write(file, std::vector<char>(gltf.begin(), gltf.end()));
    const std::string message = import_error(file);
    EXPECT_EQ(message.rfind(file.string() + ": ", 0), 0u) << message;
    std::printf("declared %s bytes: %s\n", declared, message.c_str());
    // Declared 4: Versor's check of the view against its buffer; declared 200000: the data URI
    // holds 4 bytes, which tinygltf refuses before any view is read.
    EXPECT_NE(
        message.find(std::string(declared) == "4"
                         ? "/bufferViews/0 runs past the end of buffer 0 (0 + 200000 > 4 bytes)"
                         : "Failed to decode 'uri'"),
        std::string::npos)
        << message;
  }
}

TEST(GltfBadInput, NumbersTooLargeForJsonAreRefused) {
  // Found by the importer fuzzer: nlohmann-json throws out_of_range, not parse_error, for a
  // number like this, and it escaped as an uncaught exception.
  Scratch scratch;
  const std::string gltf = R"({"asset":{"version":"2.0"},"scene":1e99999})";
  const fs::path file = scratch.dir / "huge-number.gltf";
  write(file, std::vector<char>(gltf.begin(), gltf.end()));
  const std::string message = import_error(file);
  EXPECT_EQ(message.rfind(file.string() + ": not valid JSON", 0), 0u) << message;
}

TEST(GltfBadInput, ZeroFilledAccessorsAreBoundedByTheFilesSize) {
  // An accessor without a buffer view is zeros; 2^24 elements used to be allowed (2 GiB of
  // doubles for MAT4). Now the file's buffers (or 1 MiB) bound it, and a count within the bound
  // still loads.
  Scratch scratch;
  for (const auto& [count, type, refused] :
       {std::tuple{"2147483648", "VEC3", true}, std::tuple{"16777216", "VEC3", true},
        std::tuple{"87382", "VEC3", true}, std::tuple{"87381", "VEC3", false}}) {
    const std::string gltf = std::string(R"({"asset":{"version":"2.0"},
      "accessors":[{"componentType":5126,"count":)") +
                             count + R"(,"type":")" + type + R"("}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],"scenes":[{"nodes":[0]}]})";
    const fs::path file = scratch.dir / "huge.gltf";
    write(file, std::vector<char>(gltf.begin(), gltf.end()));
    const std::string message = import_error(file);
    if (refused) {
      EXPECT_NE(message.find("claims " + std::string(count) + " elements"), std::string::npos)
          << message;
      EXPECT_NE(message.find("without any data, more than the file's 1048576-byte limit"),
                std::string::npos)
          << message;
    } else {
      // Within the bound: read (all zeros), then refused for what it is, a mesh with no area.
      EXPECT_EQ(message.find("without any data"), std::string::npos) << message;
    }
  }
}

}  // namespace
}  // namespace versor
