#include "versor/scene/vsr_format.h"
#include "hemisphere_oracle.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "assets.h"
#include "versor/error.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/animation.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"

namespace versor {
namespace {

double angle_degrees(const vec3& a, const vec3& b) {
  const glm::dvec3 x(a), y(b);
  return glm::degrees(std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)));
}

// The reference NORMAL/TANGENT directions a compact file stores octahedrally: within 0.01 degrees
// (math/octahedral_test.cpp), the handedness exact. Returns the worst angle.
double expect_near_reference_frames(const Mesh& x, const Mesh& y) {
  double worst = 0.0;
  EXPECT_EQ(x.reference_normals.size(), y.reference_normals.size()) << x.name;
  EXPECT_EQ(x.reference_tangents.size(), y.reference_tangents.size()) << x.name;
  for (size_t v = 0; v < std::min(x.reference_normals.size(), y.reference_normals.size()); ++v)
    worst = std::max(worst, angle_degrees(x.reference_normals[v], y.reference_normals[v]));
  for (size_t v = 0; v < std::min(x.reference_tangents.size(), y.reference_tangents.size()); ++v) {
    worst = std::max(worst,
                     angle_degrees(vec3(x.reference_tangents[v]), vec3(y.reference_tangents[v])));
    EXPECT_EQ(x.reference_tangents[v].w, y.reference_tangents[v].w) << x.name << " vertex " << v;
  }
  EXPECT_LE(worst, 0.01) << x.name;
  return worst;
}

enum class Reference { exact, octahedral };

void expect_same_meshes(const Scene& a, const Scene& b, Reference reference = Reference::exact) {
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    const Mesh &x = a.meshes[m], &y = b.meshes[m];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.positions, y.positions);
    EXPECT_EQ(x.uv_sets, y.uv_sets);
    EXPECT_EQ(x.joints, y.joints);
    EXPECT_EQ(x.weights, y.weights);
    EXPECT_EQ(x.indices, y.indices);
    if (reference == Reference::exact) {
      EXPECT_EQ(x.reference_normals, y.reference_normals);
      EXPECT_EQ(x.reference_tangents, y.reference_tangents);
    } else {
      expect_near_reference_frames(x, y);
    }
    ASSERT_EQ(x.frames.size(), y.frames.size());
    for (size_t v = 0; v < x.frames.size(); ++v) {
      EXPECT_EQ(x.frames[v].rotation, y.frames[v].rotation);  // bit for bit: signs matter
      EXPECT_EQ(x.frames[v].handedness, y.frames[v].handedness);
    }
  }
}

// The scene as a .vsr of `format` holds it: compact meshes as the GPU decodes them (the
// reference frames, octahedral there, are compared within their bound).
Scene as_stored(Scene scene, VertexFormat format) {
  if (format == VertexFormat::compact)
    for (Mesh& mesh : scene.meshes) mesh = decode_compact_vertices(mesh, compact_vertices(mesh));
  return scene;
}

Reference reference_of(VertexFormat format) {
  return format == VertexFormat::compact ? Reference::octahedral : Reference::exact;
}

std::string decode_error(std::vector<uint8_t> bytes) {
  try {
    decode_vsr(bytes, "test.vsr");
  } catch (const Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(VsrFormat, DefaultSceneRoundTrips) {
  const Scene scene = make_default_scene();
  for (const VertexFormat format : {VertexFormat::compact, VertexFormat::float32}) {
    SCOPED_TRACE(to_string(format));
    const Scene back = decode_vsr(encode_vsr(scene, format), "default.vsr");
    expect_same_meshes(as_stored(scene, format), back, reference_of(format));
    ASSERT_EQ(back.instances.size(), scene.instances.size());
    EXPECT_EQ(back.instances[1].node_to_world.rotation, scene.instances[1].node_to_world.rotation);
    EXPECT_EQ(back.materials[2].checker_contrast, scene.materials[2].checker_contrast);
    EXPECT_EQ(back.camera.camera_to_world.position, scene.camera.camera_to_world.position);
    // The encoding is deterministic, and a file read back and written again holds the same
    // values (a compact quaternion whose two largest components are equal has two codes that
    // decode to the same bits; either may come back).
    EXPECT_EQ(encode_vsr(scene, format), encode_vsr(scene, format));
    expect_same_meshes(back, decode_vsr(encode_vsr(back, format), "again.vsr"));
  }
  // The compact file is the smaller: 16 bytes per vertex instead of 32 + 8.
  EXPECT_LT(encode_vsr(scene).size(), encode_vsr(scene, VertexFormat::float32).size());
}

TEST(VsrFormat, EveryAssetModelRoundTripsProcessed) {
  const auto models = test::drawable_asset_models();
  VERSOR_REQUIRE_MODELS(models);
  for (const auto& file : models) {
    ImportOptions options;
    options.decode_images = false;
    const Scene scene = import_gltf(file, options);
    const std::vector<uint8_t> bytes = encode_vsr(scene);
    const Scene back = decode_vsr(bytes, file.string());
    expect_same_meshes(as_stored(scene, VertexFormat::compact), back, Reference::octahedral);
    // Nothing drifts: encoding a mesh read back gives the values it was read with.
    Scene again = back;
    for (Mesh& mesh : again.meshes) mesh = decode_compact_vertices(mesh, compact_vertices(mesh));
    expect_same_meshes(back, again);
    expect_same_meshes(back, decode_vsr(encode_vsr(back), "again.vsr"));
    for (const Mesh& mesh : back.meshes)
      EXPECT_EQ(test::triangles_with_negative_corner_pairs(mesh), 0u) << file << " " << mesh.name;
    EXPECT_EQ(back.instances.size(), scene.instances.size()) << file;
    EXPECT_EQ(back.nodes.size(), scene.nodes.size()) << file;
    EXPECT_EQ(back.images.size(), scene.images.size()) << file;
    for (size_t i = 0; i < back.images.size(); ++i)
      EXPECT_EQ(back.images[i].encoded, scene.images[i].encoded);
    // Skins and animations survive: the same pose gives the same bones.
    ASSERT_EQ(back.skins.size(), scene.skins.size()) << file;
    ASSERT_EQ(back.animations.size(), scene.animations.size()) << file;
    if (!scene.animations.empty()) {
      Scene posed = scene, posed_back = back;
      pose_scene(posed, 0, 0.6f);
      pose_scene(posed_back, 0, 0.6f);
      for (size_t k = 0; k < posed.skins.size(); ++k) {
        const auto a = bone_spatials(posed, posed.skins[k]);
        const auto b = bone_spatials(posed_back, posed_back.skins[k]);
        ASSERT_EQ(a.size(), b.size());
        for (size_t j = 0; j < a.size(); ++j) {
          EXPECT_EQ(a[j].position, b[j].position) << file;
          EXPECT_EQ(a[j].rotation, b[j].rotation) << file;
        }
      }
      for (size_t n = 0; n < posed.nodes.size(); ++n)
        EXPECT_EQ(posed.nodes[n].world.position, posed_back.nodes[n].world.position) << file;
    }
  }
}

// What a compact file does with the reference frames and indices: octahedral directions and
// 16-bit indices where they hold the mesh, float and 32-bit where they do not.
TEST(VsrFormat, CompactFilesNarrowReferenceFramesAndIndicesOnlyWhereLossless) {
  Scene scene = make_default_scene();
  const size_t bytes = encode_vsr(scene).size();
  // A reference normal that is not unit length keeps its length: that mesh stays float.
  Mesh& odd = scene.meshes[0];
  ASSERT_FALSE(odd.reference_normals.empty());
  odd.reference_normals[0] *= 2.0f;
  const Scene back = decode_vsr(encode_vsr(scene), "odd.vsr");
  EXPECT_EQ(back.meshes[0].reference_normals, odd.reference_normals);
  EXPECT_EQ(back.meshes[0].reference_tangents, odd.reference_tangents);
  EXPECT_GT(encode_vsr(scene).size(), bytes);
  // Past 65,536 vertices the indices are 32-bit, and come back as they were.
  Scene big = make_default_scene();
  Mesh torus_mesh = torus(1.0f, 0.25f, 512, 128);
  ASSERT_GT(torus_mesh.vertex_count(), 65536u);
  big.meshes[0] = torus_mesh;
  const Scene big_back = decode_vsr(encode_vsr(big), "big.vsr");
  EXPECT_EQ(big_back.meshes[0].indices, torus_mesh.indices);
  EXPECT_GT(*std::max_element(torus_mesh.indices.begin(), torus_mesh.indices.end()), 65535u);
}

TEST(VsrFormat, DamageIsDetectedAndNamed) {
  const std::vector<uint8_t> good = encode_vsr(make_default_scene());
  EXPECT_EQ(decode_error({}), "test.vsr: not a Versor scene file (.vsr)");
  std::vector<uint8_t> bad_magic = good;
  bad_magic[6] = '\n';
  EXPECT_EQ(decode_error(bad_magic), "test.vsr: not a Versor scene file (.vsr)");
  std::vector<uint8_t> other_version = good;
  other_version[8] = uint8_t(kVsrVersion + 1);
  EXPECT_EQ(decode_error(other_version),
            "test.vsr: .vsr version " + std::to_string(kVsrVersion + 1) +
                ", this build reads version " + std::to_string(kVsrVersion) +
                " (convert the source file again)");
  std::vector<uint8_t> truncated(good.begin(), good.end() - 100);
  EXPECT_NE(decode_error(truncated).find("truncated or padded"), std::string::npos);
  // Every flipped bit in the payload is caught by the checksum.
  for (size_t at = 32; at < good.size(); at += good.size() / 97) {
    std::vector<uint8_t> flipped = good;
    flipped[at] ^= 0x10;
    EXPECT_EQ(decode_error(flipped), "test.vsr: checksum mismatch, the file is damaged")
        << "byte " << at;
  }
}

// A payload cut short or altered but with a matching header, as a hostile file would be: the
// reader's own bounds and validity checks must catch every one without crashing.
std::vector<uint8_t> rewrapped(std::vector<uint8_t> file, size_t payload_size) {
  file.resize(32 + payload_size);
  uint64_t hash = 14695981039346656037ull;
  for (size_t i = 32; i < file.size(); ++i) hash = (hash ^ file[i]) * 1099511628211ull;
  std::memcpy(file.data() + 16, &payload_size, 8);
  std::memcpy(file.data() + 24, &hash, 8);
  return file;
}

TEST(VsrFormat, ConsistentButTruncatedPayloadsAreRefusedCleanly) {
  const std::vector<uint8_t> good = encode_vsr(make_default_scene());
  const size_t payload = good.size() - 32;
  for (size_t cut = 0; cut < payload; cut += 1 + payload / 211) {
    const std::string message = decode_error(rewrapped(good, cut));
    EXPECT_EQ(message.rfind("test.vsr: ", 0), 0u) << message;
    EXPECT_NE(message, "accepted") << "cut at " << cut;
  }
  // A count far larger than the file: refused before any allocation.
  std::vector<uint8_t> huge = good;
  const uint64_t lots = uint64_t(1) << 60;
  std::memcpy(huge.data() + 32, &lots, 8);  // the scene name's length
  EXPECT_NE(decode_error(rewrapped(huge, payload)).find("more than the file holds"),
            std::string::npos);
}

TEST(VsrFormat, LoadNamesAMissingFile) {
  try {
    load_vsr("/nonexistent/scene.vsr");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.vsr: no such file");
  }
}

}  // namespace
}  // namespace versor
