#include "versor/geometry/tangent_generation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "random_math.h"
#include "versor/error.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/geometry/vertex_encoding.h"
#include "versor/geometry/vertex_streams.h"

namespace versor {
namespace {

float angle_degrees(const vec3& a, const vec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

// glTF-style streams of a procedural mesh, whose analytic frames are the oracle.
VertexStreams streams_of(const Mesh& mesh, bool with_tangents) {
  VertexStreams s;
  s.name = mesh.name;
  s.positions = mesh.positions;
  s.uv_sets[0] = mesh.uv_sets[0];
  s.indices = mesh.indices;
  for (const TangentFrame& f : mesh.tangent_frames) {
    s.normals.push_back(f.normal());
    if (with_tangents) s.tangents.push_back(vec4(f.tangent(), f.handedness));
  }
  return s;
}

TEST(TangentGeneration, MatchesAnalyticTangentsAndHandednessOnAMirroredSphere) {
  const Mesh sphere = uv_sphere(1.0f, 96, 48, /*mirrored_uv=*/true);
  TangentFrameReport report;
  const Mesh generated = build_mesh(streams_of(sphere, false), &report);
  EXPECT_EQ(report.source, TangentSource::generated_tangents);
  float worst = 0.0f;
  size_t compared = 0;
  for (size_t v = 0; v < generated.vertex_count(); ++v) {
    const vec3 p = generated.positions[v];
    if (std::abs(p.y) > 0.95f || std::abs(p.z) < 1e-3f) continue;  // poles and the mirror seam
    // The analytic frame at this point: find the source vertex with the same position and UV.
    for (size_t s = 0; s < sphere.vertex_count(); ++s) {
      if (sphere.positions[s] == p && sphere.uv_sets[0][s] == generated.uv_sets[0][v]) {
        worst = std::max(worst,
                         angle_degrees(generated.tangent_frames[v].tangent(), sphere.tangent_frames[s].tangent()));
        // The procedural frame has B = +dP/dv; glTF's has B = -dP/dv (v runs down the image).
        EXPECT_EQ(generated.tangent_frames[v].handedness, -sphere.tangent_frames[s].handedness) << "vertex " << v;
        ++compared;
        break;
      }
    }
  }
  EXPECT_GT(compared, generated.vertex_count() / 2);
  std::printf("generated vs analytic tangent on a 96x48 sphere: max %.3f degrees\n", worst);
  EXPECT_LT(worst, 1.0f);
}

TEST(TangentGeneration, OppositeOrientationsSplitAVertex) {
  // Two triangles sharing vertex 0 with UVs mirrored across the shared edge.
  const std::vector<vec3> positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(-1, 0, 0)};
  const std::vector<vec3> normals(4, vec3(0, 0, 1));
  const std::vector<vec2> uvs = {vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0)};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  const GeneratedTangents t = generate_tangents(positions, normals, uvs, indices);
  EXPECT_EQ(t.tangents.size(), 6u);  // vertices 0 and 2 appear with both orientations
  // glTF signs: a counter-clockwise UV triangle has w = -1 (bitangent -dP/dv, up the image).
  EXPECT_EQ(t.tangents[t.indices[0]], vec4(1, 0, 0, -1));
  EXPECT_EQ(t.tangents[t.indices[5]],
            vec4(-1, 0, 0, 1));  // u grows towards -x on the mirrored side
}

TEST(FlatNormals, OneVertexPerCornerWithTheFaceNormal) {
  const std::vector<vec3> positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1)};
  const FlatNormals flat = flat_normals(positions, {0, 1, 2, 0, 3, 1});
  ASSERT_EQ(flat.normals.size(), 6u);
  EXPECT_EQ(flat.normals[0], vec3(0, 0, 1));
  EXPECT_EQ(flat.normals[3], vec3(0, 1, 0));
  EXPECT_EQ(flat.source_vertex[4], 3u);
}

TEST(VertexStreams, SuppliedTangentsAreReproduced) {
  const Mesh torus_mesh = torus(1.0f, 0.3f, 32, 16);
  TangentFrameReport report;
  const Mesh built = build_mesh(streams_of(torus_mesh, true), &report);
  EXPECT_EQ(report.source, TangentSource::supplied_tangents);
  EXPECT_LT(report.max_normal_error_degrees, 1e-3f);
  EXPECT_LT(report.max_tangent_error_degrees, 1e-3f);
  ASSERT_EQ(built.vertex_count(), torus_mesh.vertex_count());
  for (size_t v = 0; v < built.vertex_count(); ++v) {
    EXPECT_LT(angle_degrees(built.tangent_frames[v].bitangent(), torus_mesh.tangent_frames[v].bitangent()), 1e-3f);
  }
}

TEST(VertexStreams, WithoutNormalsFlatNormalsAreUsedAndTangentsIgnored) {
  VertexStreams s;
  s.name = "flat";
  s.positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, -1)};
  s.indices = {0, 1, 2, 0, 2, 3};
  s.tangents = std::vector<vec4>(4, vec4(1, 0, 0, 1));
  TangentFrameReport report;
  const Mesh mesh = build_mesh(s, &report);
  EXPECT_TRUE(report.flat_normals);
  EXPECT_EQ(report.source, TangentSource::normal_only);  // no UVs either
  EXPECT_EQ(mesh.vertex_count(), 6u);
  EXPECT_LT(glm::length(mesh.tangent_frames[0].normal() - vec3(0, 0, 1)), 1e-6f);
  EXPECT_LT(glm::length(mesh.tangent_frames[3].normal() - vec3(-1, 0, 0)), 1e-6f);
}

TEST(VertexStreams, NormalOnlyFramesKeepTheNormal) {
  const Mesh sphere = uv_sphere(1.0f, 16, 8, false);
  VertexStreams s = streams_of(sphere, false);
  s.uv_sets[0].clear();
  TangentFrameReport report;
  const Mesh mesh = build_mesh(s, &report);
  EXPECT_EQ(report.source, TangentSource::normal_only);
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_LT(angle_degrees(mesh.tangent_frames[v].normal(), s.normals[v]), 1e-3f);
  }
}

TEST(VertexStreams, BadDataIsReportedWithTheNameAndTheProblem) {
  const Mesh plane = ground_plane(1.0f, 1.0f);
  const auto message = [&](auto&& change) -> std::string {
    VertexStreams s = streams_of(plane, true);
    s.name = "file.gltf: mesh 'm' primitive 0";
    change(s);
    try {
      build_mesh(s);
    } catch (const Error& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message([](VertexStreams& s) { s.positions[1].x = NAN; }),
            "file.gltf: mesh 'm' primitive 0: POSITION 1 is not finite");
  EXPECT_EQ(message([](VertexStreams& s) { s.normals[2] = vec3(0.0f); }),
            "file.gltf: mesh 'm' primitive 0: NORMAL 2 has zero length");
  EXPECT_EQ(message([](VertexStreams& s) { s.tangents[0].w = 0.0f; }),
            "file.gltf: mesh 'm' primitive 0: TANGENT 0 has handedness w = 0.000000, not +1 or -1");
  EXPECT_EQ(message([](VertexStreams& s) { s.indices[3] = 17; }),
            "file.gltf: mesh 'm' primitive 0: index 3 is 17, out of range for 4 vertices");
  EXPECT_EQ(message([](VertexStreams& s) { s.uv_sets[0].pop_back(); }),
            "file.gltf: mesh 'm' primitive 0: TEXCOORD_0 has 3 values for 4 positions");
  EXPECT_EQ(message([](VertexStreams& s) { s.indices.pop_back(); }),
            "file.gltf: mesh 'm' primitive 0: 5 indices do not make whole triangles");
}

TEST(VertexEncoding, Snorm16ErrorIsSmallAndKeepsTheSign) {
  test::RandomMath random(50);
  std::vector<TangentFrame> frames;
  for (int i = 0; i < 100000; ++i) frames.push_back(TangentFrame{random.rotation(), random.sign()});
  const EncodingError error = measure_encoding_error(frames, FrameEncoding::snorm16);
  std::printf("snorm16 quaternion: max normal error %.4f, max tangent error %.4f degrees\n",
              error.max_normal_degrees, error.max_tangent_degrees);
  EXPECT_LT(error.max_normal_degrees, 0.01f);
  EXPECT_LT(error.max_tangent_degrees, 0.01f);
  EXPECT_GT(error.max_normal_degrees, 0.0f);  // it is a lossy encoding
  EXPECT_EQ(measure_encoding_error(frames, FrameEncoding::float32).max_normal_degrees, 0.0f);
  const quat q = glm::normalize(quat(-0.5f, 0.1f, -0.7f, 0.2f));
  EXPECT_LT(glm::length(decode_snorm16(encode_snorm16(q)) - q), 1e-4f);  // sign kept
  // The byte counts follow the types the encodings store: a position + handedness vec4 and the
  // frame as a float vec4, or as the four int16 encode_snorm16 returns.
  EXPECT_EQ(frame_bytes_per_vertex(FrameEncoding::float32), sizeof(vec4) + sizeof(vec4));
  EXPECT_EQ(frame_bytes_per_vertex(FrameEncoding::snorm16),
            sizeof(vec4) + sizeof(encode_snorm16(q)));
}

}  // namespace
}  // namespace versor

namespace versor {
namespace {

TEST(TangentGeneration, VerticesSharingPositionNormalAndUvKeepTheirOtherAttributes) {
  // Found in review: two vertices equal in position, normal and TEXCOORD_0 but not TEXCOORD_1
  // (a lightmap seam) must stay two vertices.
  VertexStreams s;
  s.name = "lightmap seam";
  s.positions = {vec3(0, 0, 0), vec3(1, 0, 0), vec3(0, 1, 0),
                 vec3(1, 0, 0), vec3(0, 1, 0), vec3(1, 1, 0)};
  s.normals = std::vector<vec3>(6, vec3(0, 0, 1));
  s.uv_sets[0] = {vec2(0, 0), vec2(1, 0), vec2(0, 1), vec2(1, 0), vec2(0, 1), vec2(1, 1)};
  s.uv_sets[1] = {vec2(0.2f, 0.1f), vec2(0.3f, 0.1f), vec2(0.2f, 0.2f),
                  vec2(0.7f, 0.7f), vec2(0.8f, 0.7f), vec2(0.8f, 0.8f)};
  s.indices = {0, 1, 2, 3, 5, 4};
  const Mesh mesh = build_mesh(s);
  ASSERT_EQ(mesh.vertex_count(), 6u);
  EXPECT_EQ(mesh.uv_sets[1][mesh.indices[3]], vec2(0.7f, 0.7f));
  EXPECT_EQ(mesh.uv_sets[1][mesh.indices[5]], vec2(0.8f, 0.7f));
  // Their tangents are still pooled: the shared corners get one tangent.
  EXPECT_EQ(mesh.tangent_frames[mesh.indices[1]].tangent(), mesh.tangent_frames[mesh.indices[3]].tangent());
}

}  // namespace
}  // namespace versor
