// Import of transforms a spatial cannot hold, mirroring, cameras and KHR_lights_punctual, on a
// small hand-written file (tests/scene/data/transforms_cameras_lights.gltf), and the processed
// glTF export read back.
#include <gtest/gtest.h>

#include "assets.h"

#include <cmath>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "versor/error.h"
#include "versor/scene/gltf_export.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/vsr_format.h"

namespace versor {
namespace {

const std::filesystem::path kFile =
    std::filesystem::path(VERSOR_TEST_DATA) / "transforms_cameras_lights.gltf";

const Instance& instance_named(const Scene& scene, const std::string& name) {
  for (const Instance& i : scene.instances) {
    if (i.name == name) return i;
  }
  throw Error("no instance " + name);
}

TEST(GltfFeatures, NonUniformScaleIsReportedAndApproximatedByTheGeometricMean) {
  ImportReport report;
  const Scene scene = import_gltf(kFile, {}, &report);
  ASSERT_EQ(report.transforms.size(), 1u);
  const TransformIssue& issue = report.transforms[0];
  EXPECT_EQ(issue.node, "stretched");
  // Scale (1, 2, 1): uniform cbrt(2); the worst axis is off by 2 / cbrt(2) - 1.
  EXPECT_NEAR(issue.scale_deviation, 2.0f / std::cbrt(2.0f) - 1.0f, 1e-5f);
  EXPECT_NEAR(issue.shear, 0.0f, 1e-6f);
  EXPECT_NEAR(instance_named(scene, "stretched").node_to_world.scale, std::cbrt(2.0f), 1e-5f);
}

TEST(GltfFeatures, RefusingUnrepresentableTransformsNamesTheNode) {
  ImportOptions options;
  options.unrepresentable = UnrepresentableTransform::refuse;
  try {
    import_gltf(kFile, options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("node 'stretched': its transform has non-uniform scale"),
              std::string::npos)
        << e.what();
  }
}

// A zero scale hides a node and its children: the file imports with a warning naming the node,
// and the hidden instances are kept (an animation may scale them up) but collapse to a point.
TEST(GltfFeatures, AZeroScaleHidesTheNodeAndItsChildrenInsteadOfRefusingTheFile) {
  std::ifstream in(kFile);
  nlohmann::json gltf = nlohmann::json::parse(in);
  const size_t hidden = gltf["nodes"].size(), child = hidden + 1;
  gltf["nodes"].push_back({{"name", "hidden"},
                           {"mesh", 0},
                           {"scale", {0, 0, 0}},
                           {"translation", {0, 3, -5}},
                           {"children", {child}}});
  gltf["nodes"].push_back({{"name", "hidden child"}, {"mesh", 0}, {"translation", {1, 0, 0}}});
  gltf["scenes"][0]["nodes"].push_back(hidden);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "versor_hidden_node_test.gltf";
  std::ofstream(file) << gltf.dump();
  ImportReport report;
  const Scene scene = import_gltf(file, {}, &report);
  std::filesystem::remove(file);
  bool warned = false;
  for (const std::string& w : report.warnings)
    warned |= w.find("node 'hidden': its transform has a scale of zero") != std::string::npos;
  EXPECT_TRUE(warned);
  for (const char* name : {"hidden", "hidden child"}) {
    const Instance& i = instance_named(scene, name);
    EXPECT_GT(i.node_to_world.scale, 0.0f) << name;
    EXPECT_LT(i.node_to_world.scale, 1e-9f) << name;  // collapses to a point
  }
  EXPECT_EQ(instance_named(scene, "plain").node_to_world.scale, 1.0f);  // the rest is untouched
}

TEST(GltfFeatures, MirroredNodeDrawsAMirroredCopyWithFlippedHandednessAndWinding) {
  ImportReport report;
  const Scene scene = import_gltf(kFile, {}, &report);
  EXPECT_EQ(report.mirrored_nodes, 1u);
  const Instance& plain = instance_named(scene, "plain");
  const Instance& mirrored = instance_named(scene, "mirrored");
  ASSERT_NE(plain.mesh, mirrored.mesh);
  const Mesh& a = scene.meshes[plain.mesh];
  const Mesh& b = scene.meshes[mirrored.mesh];
  EXPECT_EQ(mirrored.node_to_world.scale, 1.0f);
  for (size_t v = 0; v < a.vertex_count(); ++v) {
    EXPECT_EQ(b.tangent_frames[v].handedness, -a.tangent_frames[v].handedness);
    // World position of a mirrored vertex: the file's matrix scale(-1, 1, 1) then translate.
    const vec3 expected = vec3(-a.positions[v].x - 2.0f, a.positions[v].y, a.positions[v].z - 5.0f);
    EXPECT_LT(glm::length(mirrored.node_to_world.apply_point(b.positions[v]) - expected), 1e-5f);
    // The normal still faces +z in the world (a reflection in x leaves it).
    EXPECT_LT(glm::length(mirrored.node_to_world.apply_direction(b.tangent_frames[v].normal()) -
                          vec3(0, 0, 1)),
              1e-5f);
  }
  EXPECT_EQ(b.indices[1], a.indices[2]);  // winding reversed
}

TEST(GltfFeatures, CamerasAndLightsArePlacedByTheirNodes) {
  const Scene scene = import_gltf(kFile);
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, "lens");
  EXPECT_NEAR(scene.cameras[0].camera.fov_y, 0.7f, 1e-6f);
  EXPECT_NEAR(scene.cameras[0].aspect_ratio, 1.5f, 1e-6f);
  EXPECT_EQ(scene.cameras[0].camera.camera_to_world.position, vec3(0, 0, 3));
  ASSERT_EQ(scene.lights.size(), 3u);
  const PunctualLight& sun = scene.lights[0];
  EXPECT_EQ(sun.type, LightType::directional);
  EXPECT_EQ(sun.color, vec3(1.0f, 0.9f, 0.8f));
  // Rotated -90 degrees about x, the node's -z axis points down.
  EXPECT_LT(glm::length(sun.direction - vec3(0, -1, 0)), 1e-5f);
  EXPECT_EQ(scene.lights[1].type, LightType::point);
  EXPECT_EQ(scene.lights[1].position, vec3(1, 2, 3));
  EXPECT_EQ(scene.lights[1].range, 10.0f);
  const PunctualLight& torch = scene.lights[2];
  EXPECT_EQ(torch.type, LightType::spot);
  EXPECT_NEAR(torch.outer_cone, 0.5f, 1e-6f);
  // Child of a node turned 90 degrees about y at (0, 1, 0): its (0, 0, 1) lands at (1, 1, 0) and
  // its -z axis points to -x.
  EXPECT_LT(glm::length(torch.position - vec3(1, 1, 0)), 1e-5f);
  EXPECT_LT(glm::length(torch.direction - vec3(-1, 0, 0)), 1e-5f);
}

TEST(GltfFeatures, ExportedGltfReadsBackWithTheSameFrames) {
  ImportReport report;
  const Scene scene = import_gltf(kFile, {}, &report);
  const auto out = std::filesystem::temp_directory_path() / "versor-export-test" / "out.gltf";
  export_processed_gltf(kFile, scene, report.primitives.size(), out);
  ImportOptions plain;
  plain.hemisphere = false;
  ImportReport back_report;
  const Scene back = import_gltf(out, plain, &back_report);
  EXPECT_EQ(back_report.primitives[0].tangent_frames.source, TangentSource::supplied_tangents);
  const Mesh& a = scene.meshes[0];
  const Mesh& b = back.meshes[0];
  ASSERT_EQ(a.vertex_count(), b.vertex_count());
  for (size_t v = 0; v < a.vertex_count(); ++v) {
    EXPECT_EQ(a.positions[v], b.positions[v]);
    EXPECT_EQ(a.tangent_frames[v].handedness, b.tangent_frames[v].handedness);
    EXPECT_LT(glm::length(a.tangent_frames[v].normal() - b.tangent_frames[v].normal()), 1e-6f);
    EXPECT_LT(glm::length(a.tangent_frames[v].tangent() - b.tangent_frames[v].tangent()), 1e-6f);
  }
  std::filesystem::remove_all(out.parent_path());
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = (uint32_t(bytes[i]) << 16) |
                       (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += table[(n >> 18) & 63];
    out += table[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[n & 63] : '=';
  }
  return out;
}

// One triangle whose COLOR_0 is stored as `type` of `component` (normalized when asked), the
// values given as the file's integers or floats.
Scene triangle_with_colors(const char* type, int component, bool normalized,
                           const std::vector<double>& values) {
  std::vector<uint8_t> bytes;
  const auto put = [&](const void* p, size_t n) {
    bytes.insert(bytes.end(), static_cast<const uint8_t*>(p), static_cast<const uint8_t*>(p) + n);
  };
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  put(positions, sizeof(positions));
  for (double v : values) {
    if (component == 5126) {
      const float f = float(v);
      put(&f, 4);
    } else if (component == 5121) {
      const uint8_t b = uint8_t(v);
      put(&b, 1);
    } else {
      const uint16_t s = uint16_t(v);
      put(&s, 2);
    }
  }
  while (bytes.size() % 4) bytes.push_back(0);
  const size_t colour_bytes = bytes.size() - sizeof(positions);
  nlohmann::json accessor = {
      {"bufferView", 1}, {"componentType", component}, {"count", 3}, {"type", type}};
  if (normalized) accessor["normalized"] = true;
  const nlohmann::json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"buffers",
       {{{"byteLength", bytes.size()},
         {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", sizeof(positions)}},
        {{"buffer", 0}, {"byteOffset", sizeof(positions)}, {"byteLength", colour_bytes}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5126},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}}},
        accessor}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}}}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "versor_vertex_colour_test.gltf";
  std::ofstream(file) << gltf.dump();
  try {
    Scene scene = import_gltf(file);
    std::filesystem::remove(file);
    return scene;
  } catch (...) {
    std::filesystem::remove(file);
    throw;
  }
}

// COLOR_0 as glTF allows it: VEC3 or VEC4 of float, normalized unsigned byte or normalized
// unsigned short; VEC3 colours are opaque. Flat normals split the triangle's corners, so the
// colours are compared as a set per corner position.
TEST(GltfFeatures, VertexColoursAreReadInEveryFormatGltfAllows) {
  struct Case {
    const char* type;
    int component;
    std::vector<double> values;
    std::vector<vec4> expected;
  };
  const Case cases[] = {
      {"VEC3", 5126, {1, 0, 0, 0, 1, 0, 0, 0, 0.5}, {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 0.5f, 1}}},
      {"VEC4",
       5126,
       {1, 0, 0, 0.25, 0, 1, 0, 0.5, 0, 0, 1, 1},
       {{1, 0, 0, 0.25f}, {0, 1, 0, 0.5f}, {0, 0, 1, 1}}},
      {"VEC4",
       5121,
       {255, 0, 0, 255, 0, 51, 0, 255, 0, 0, 255, 0},
       {{1, 0, 0, 1}, {0, 0.2f, 0, 1}, {0, 0, 1, 0}}},
      {"VEC3",
       5123,
       {65535, 0, 0, 0, 13107, 0, 0, 0, 65535},
       {{1, 0, 0, 1}, {0, 0.2f, 0, 1}, {0, 0, 1, 1}}}};
  for (const Case& c : cases) {
    const Scene scene = triangle_with_colors(c.type, c.component, c.component != 5126, c.values);
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    ASSERT_EQ(mesh.colors.size(), mesh.vertex_count()) << c.type << " " << c.component;
    const vec3 corners[3] = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0)};
    for (size_t v = 0; v < mesh.vertex_count(); ++v) {
      for (int k = 0; k < 3; ++k) {
        if (glm::length(mesh.positions[v] - corners[k]) > 1e-6f) continue;
        for (int i = 0; i < 4; ++i)
          EXPECT_NEAR(mesh.colors[v][i], c.expected[k][i], 1e-4f)
              << c.type << " " << c.component << " corner " << k << " component " << i;
      }
    }
  }
  // Integers that are not normalized are not colours: refused, naming the attribute.
  try {
    triangle_with_colors("VEC4", 5121, false, std::vector<double>(12, 255.0));
    ADD_FAILURE() << "unnormalized unsigned byte colours were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("COLOR_0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

Scene import_edited(const std::function<void(nlohmann::json&)>& edit, ImportReport* report) {
  std::ifstream in(std::filesystem::path(VERSOR_TEST_DATA) / "transforms_cameras_lights.gltf");
  nlohmann::json gltf = nlohmann::json::parse(in);
  edit(gltf);
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "versor_extensions_test.gltf";
  std::ofstream(file) << gltf.dump();
  struct Remove {
    std::filesystem::path file;
    ~Remove() { std::filesystem::remove(file); }
  } remove{file};
  return import_gltf(file, {}, report);
}

// glTF's rule for extensions: one in extensionsRequired that Versor does not draw refuses the
// file, quoting the rule; one only in extensionsUsed is drawn without it and named in one warning;
// one Versor draws may be required.
TEST(GltfFeatures, ExtensionsAreRefusedOrNamedNeverIgnoredSilently) {
  try {
    import_edited(
        [](nlohmann::json& g) {
          g["extensionsUsed"] = {"KHR_materials_diffuse_transmission"};
          g["extensionsRequired"] = {"KHR_materials_diffuse_transmission"};
        },
        nullptr);
    ADD_FAILURE() << "a file requiring an extension Versor does not draw was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    for (const char* part :
         {"requires the extension KHR_materials_diffuse_transmission", "which Versor does not draw",
          "MUST be listed in the top-level extensionsRequired array"})
      EXPECT_NE(message.find(part), std::string::npos) << message;
  }
  ImportReport report;
  const Scene scene = import_edited(
      [](nlohmann::json& g) {
        g["extensionsUsed"] = {"KHR_materials_diffuse_transmission", "KHR_texture_transform",
                               "EXT_lights_image_based"};
      },
      &report);
  EXPECT_FALSE(scene.instances.empty());
  int naming = 0;
  for (const std::string& w : report.warnings) {
    if (w.find("KHR_materials_diffuse_transmission") == std::string::npos) continue;
    ++naming;
    EXPECT_NE(w.find("EXT_lights_image_based"), std::string::npos) << w;
    EXPECT_EQ(w.find("KHR_texture_transform"), std::string::npos) << w << " (drawn, not named)";
  }
  EXPECT_EQ(naming, 1) << "one warning per file names the extensions drawn without";
  EXPECT_NO_THROW(import_edited(
      [](nlohmann::json& g) {
        g["extensionsUsed"] = {"KHR_texture_transform", "KHR_materials_emissive_strength",
                               "KHR_materials_anisotropy"};
        g["extensionsRequired"] = {"KHR_texture_transform", "KHR_materials_emissive_strength",
                                   "KHR_materials_anisotropy"};
      },
      nullptr));
}

// KHR_materials_anisotropy as AnisotropyRotationTest writes it: strength, rotation (radians) and
// the direction texture, kept through the .vsr format.
TEST(GltfFeatures, AnisotropyIsReadFromItsExtension) {
  const auto file = test::asset_model("AnisotropyRotationTest/AnisotropyRotationTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  ImportOptions options;
  options.decode_images = false;  // the .vsr keeps the encoded images
  const Scene scene = import_gltf(file, options);
  ASSERT_EQ(scene.materials.size(), 6u);
  const Scene copy = decode_vsr(encode_vsr(scene), "anisotropy.vsr");
  for (const Scene* s : {&scene, &copy}) {
    const auto& m = s->materials;
    EXPECT_FLOAT_EQ(m[0].anisotropy_strength, 0.5f);
    EXPECT_FLOAT_EQ(m[0].anisotropy_rotation, 0.0f);
    EXPECT_EQ(m[0].anisotropy_texture.texture, -1);
    EXPECT_NEAR(m[1].anisotropy_rotation, 0.523598775598f, 1e-6f);  // 30 degrees
    EXPECT_EQ(m[2].anisotropy_texture.texture, 2);
    EXPECT_NEAR(m[3].anisotropy_rotation, 0.349065850398866f, 1e-6f);  // 20 degrees
    EXPECT_EQ(m[3].anisotropy_texture.texture, 3);
    EXPECT_FLOAT_EQ(m[4].anisotropy_strength, 0.0f);  // the normal-map imitation: no extension
  }
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

// glTF's sampler modes as Versor keeps them: TextureSettingsTest's five samplers (NEAREST_MIPMAP_
// LINEAR minification, wrap modes in each combination), and the mip mode of every minFilter.
TEST(GltfFeatures, SamplerFiltersAndWrapModesAreKeptAsGltfMapsThem) {
  const auto file = test::asset_model("TextureSettingsTest/TextureSettingsTest.gltf");
  VERSOR_REQUIRE_MODEL(file);
  const Scene scene = import_gltf(file);
  ASSERT_EQ(scene.samplers.size(), 5u);
  const Wrap expected[5][2] = {{Wrap::repeat, Wrap::repeat},
                               {Wrap::repeat, Wrap::clamp_to_edge},
                               {Wrap::clamp_to_edge, Wrap::repeat},
                               {Wrap::repeat, Wrap::mirrored_repeat},
                               {Wrap::mirrored_repeat, Wrap::repeat}};
  for (size_t i = 0; i < 5; ++i) {
    const Sampler& s = scene.samplers[i];
    EXPECT_EQ(s.mag, Filter::linear) << i;
    EXPECT_EQ(s.min, Filter::nearest) << i;  // 9986: NEAREST_MIPMAP_LINEAR
    EXPECT_TRUE(s.mipmaps) << i;
    EXPECT_EQ(s.mip, Filter::linear) << i;
    EXPECT_EQ(s.wrap_u, expected[i][0]) << i;
    EXPECT_EQ(s.wrap_v, expected[i][1]) << i;
  }
  // Every minFilter: (min filter, mip-mapped, mip mode).
  std::ifstream in(file);
  nlohmann::json gltf = nlohmann::json::parse(in);
  const struct {
    int min_filter;
    Filter min;
    bool mipmaps;
    Filter mip;
  } filters[] = {
      {9728, Filter::nearest, false, Filter::linear}, {9729, Filter::linear, false, Filter::linear},
      {9984, Filter::nearest, true, Filter::nearest}, {9985, Filter::linear, true, Filter::nearest},
      {9986, Filter::nearest, true, Filter::linear},  {9987, Filter::linear, true, Filter::linear}};
  // A copy of the model's folder (its buffers and images are found beside the file).
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "versor_sampler_test";
  std::filesystem::remove_all(folder);
  std::filesystem::copy(file.parent_path(), folder);
  for (const auto& f : filters) {
    gltf["samplers"][0]["minFilter"] = f.min_filter;
    std::ofstream(folder / "TextureSettingsTest.gltf") << gltf.dump();
    try {
      const Scene s = import_gltf(folder / "TextureSettingsTest.gltf");
      EXPECT_EQ(s.samplers[0].min, f.min) << f.min_filter;
      EXPECT_EQ(s.samplers[0].mipmaps, f.mipmaps) << f.min_filter;
      if (f.mipmaps) {
        EXPECT_EQ(s.samplers[0].mip, f.mip) << f.min_filter;
      }
    } catch (const Error& e) {
      ADD_FAILURE() << f.min_filter << ": " << e.what();
    }
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace versor
