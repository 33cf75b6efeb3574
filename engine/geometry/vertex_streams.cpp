#include "versor/geometry/vertex_streams.h"

#include <cmath>

#include "versor/error.h"
#include "versor/geometry/tangent_generation.h"

namespace versor {

namespace {

void remap_all(VertexStreams& s, const std::vector<uint32_t>& source) {
  pick_vertices(s.positions, source);
  pick_vertices(s.normals, source);
  pick_vertices(s.tangents, source);
  for (std::vector<vec2>& uvs : s.uv_sets) pick_vertices(uvs, source);
  pick_vertices(s.colors, source);
  for (InfluenceSet& set : s.influences) {
    pick_vertices(set.joints, source);
    pick_vertices(set.weights, source);
  }
  for (MorphTarget& target : s.targets)
    for_each_target_stream([&](const char*, auto& deltas) { pick_vertices(deltas, source); },
                           target);
}

bool finite(const vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

float angle_degrees(const vec3& a, const vec3& b) {
  return glm::degrees(std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)));
}

void check_sizes(const VertexStreams& s) {
  const size_t n = s.positions.size();
  const auto check = [&](size_t count, const char* what) {
    if (count != 0 && count != n) {
      throw Error(s.name + ": " + what + " has " + std::to_string(count) + " values for " +
                  std::to_string(n) + " positions");
    }
  };
  check(s.normals.size(), "NORMAL");
  check(s.tangents.size(), "TANGENT");
  for (size_t set = 0; set < kUvSetCount; ++set)
    check(s.uv_sets[set].size(), uv_set_name(set).c_str());
  check(s.colors.size(), "COLOR_0");
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    check(s.influences[set].joints.size(), vertex_stream_name(joints_stream(set)).c_str());
    check(s.influences[set].weights.size(), vertex_stream_name(weights_stream(set)).c_str());
  }
  for (const MorphTarget& target : s.targets) {
    check(target.positions.size(), "a morph target's POSITION");
    check(target.normals.size(), "a morph target's NORMAL");
    check(target.tangents.size(), "a morph target's TANGENT");
  }
  for (const InfluenceSet& set : s.influences) {
    if (set.joints.size() != set.weights.size())
      throw Error(s.name + ": JOINTS and WEIGHTS come in pairs");
  }
  if (n == 0) throw Error(s.name + ": no vertices");
  if (s.indices.empty() || s.indices.size() % 3 != 0) {
    throw Error(s.name + ": " + std::to_string(s.indices.size()) +
                " indices do not make whole triangles");
  }
  for (size_t i = 0; i < s.indices.size(); ++i) {
    if (s.indices[i] >= n) {
      throw Error(s.name + ": index " + std::to_string(i) + " is " + std::to_string(s.indices[i]) +
                  ", out of range for " + std::to_string(n) + " vertices");
    }
  }
  for (size_t v = 0; v < n; ++v) {
    if (!finite(s.positions[v]))
      throw Error(s.name + ": POSITION " + std::to_string(v) + " is not finite");
  }
}

}  // namespace

const char* tangent_source_name(TangentSource source) {
  switch (source) {
    case TangentSource::supplied_tangents:
      return "supplied tangents";
    case TangentSource::generated_tangents:
      return "generated tangents";
    case TangentSource::normal_only:
      return "normal only";
  }
  return "?";
}

Mesh build_mesh(const VertexStreams& input, TangentFrameReport* report_out) {
  check_sizes(input);
  VertexStreams s = input;
  TangentFrameReport report;
  if (s.normals.empty()) {
    // glTF: without NORMAL, flat normals, and any TANGENT is ignored.
    const FlatNormals flat = flat_normals(s.positions, s.indices);
    remap_all(s, flat.source_vertex);
    s.normals = flat.normals;
    s.indices = flat.indices;
    s.tangents.clear();
    report.flat_normals = true;
  }
  for (size_t v = 0; v < s.normals.size(); ++v) {
    const float length = glm::length(s.normals[v]);
    if (!finite(s.normals[v]) || !(length > 0.0f)) {
      throw Error(s.name + ": NORMAL " + std::to_string(v) +
                  (finite(s.normals[v]) ? " has zero length" : " is not finite"));
    }
    s.normals[v] /= length;
  }
  const bool known_set = s.tangent_uv_set > 0 && size_t(s.tangent_uv_set) < kUvSetCount;
  const std::vector<vec2>& tangent_uvs = s.uv_sets[known_set ? size_t(s.tangent_uv_set) : 0];

  std::vector<TangentFrame> frames;
  std::vector<vec4> reference_tangents;
  if (!s.tangents.empty()) {
    reference_tangents = s.tangents;
    report.source = TangentSource::supplied_tangents;
    for (size_t v = 0; v < s.positions.size(); ++v) {
      const vec4 t = s.tangents[v];
      if (!std::isfinite(t.w) || t.w == 0.0f) {
        throw Error(s.name + ": TANGENT " + std::to_string(v) +
                    " has handedness w = " + std::to_string(t.w) + ", not +1 or -1");
      }
      TangentFrame frame;
      try {
        frame = tangent_frame_from_normal_tangent(s.normals[v], vec3(t), t.w);
        report.max_tangent_error_degrees =
            std::max(report.max_tangent_error_degrees,
                     angle_degrees(frame.tangent(), glm::normalize(vec3(t))));
      } catch (const Error&) {
        // A zero, non-finite or normal-parallel tangent: keep the normal, make up the tangent.
        frame = tangent_frame_from_normal(s.normals[v]);
        frame.handedness = t.w > 0.0f ? 1.0f : -1.0f;
        reference_tangents[v] =
            vec4(frame.tangent(), frame.handedness);  // the reference gets the same made-up tangent
        ++report.degenerate_tangents;
      }
      report.max_normal_error_degrees =
          std::max(report.max_normal_error_degrees, angle_degrees(frame.normal(), s.normals[v]));
      frames.push_back(frame);
    }
  } else if (!tangent_uvs.empty()) {
    report.source = TangentSource::generated_tangents;
    const std::vector<vec2> uvs = tangent_uvs;
    const GeneratedTangents generated = generate_tangents(s.positions, s.normals, uvs, s.indices);
    std::vector<uint8_t> seen(s.positions.size(), 0);
    for (uint32_t source : generated.source_vertex) report.handedness_splits += seen[source]++ > 0;
    remap_all(s, generated.source_vertex);
    s.indices = generated.indices;
    report.degenerate_tangents = generated.degenerate_vertices;
    reference_tangents = generated.tangents;
    for (size_t v = 0; v < s.positions.size(); ++v) {
      const vec4 t = generated.tangents[v];
      frames.push_back(tangent_frame_from_normal_tangent(s.normals[v], vec3(t), t.w));
      report.max_normal_error_degrees = std::max(
          report.max_normal_error_degrees, angle_degrees(frames.back().normal(), s.normals[v]));
    }
  } else {
    report.source = TangentSource::normal_only;
    for (const vec3& n : s.normals) {
      frames.push_back(tangent_frame_from_normal(n));
      // Any tangent will do without a normal map; this one is perpendicular to the normal.
      const vec3 axis = std::abs(n.x) < 0.9f ? vec3(1, 0, 0) : vec3(0, 1, 0);
      reference_tangents.push_back(vec4(glm::normalize(axis - n * glm::dot(n, axis)), 1.0f));
    }
  }

  Mesh mesh;
  mesh.name = s.name;
  mesh.positions = std::move(s.positions);
  mesh.tangent_frames = std::move(frames);
  mesh.uv_sets = std::move(s.uv_sets);
  if (mesh.uv_sets[0].empty()) mesh.uv_sets[0].assign(mesh.positions.size(), vec2(0.0f));
  mesh.colors = std::move(s.colors);
  mesh.influences = std::move(s.influences);
  mesh.reference_normals = s.normals;
  mesh.reference_tangents = std::move(reference_tangents);
  mesh.indices = std::move(s.indices);
  mesh.targets = std::move(s.targets);
  mesh.target_weights = std::move(s.target_weights);
  mesh.target_weights.resize(mesh.targets.size(), 0.0f);
  validate(mesh);
  if (report_out) *report_out = report;
  return mesh;
}

}  // namespace versor
