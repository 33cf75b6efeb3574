// Mirrors survive animation: a glTF file (written by the test) with an animated node under a
// mirrored parent, nodes mirrored on each axis and animated, and a child of an animated mirrored
// node, posed at several times. The oracle is glTF's own definition: world matrices multiplied
// out in double precision from the nodes' translation, rotation and (negative) scale with the
// animated values put in, applied to the file's vertices; Versor's spatials applied to the
// vertices of the mesh it draws (mirrored copies for mirrored nodes) must land on the same points
// with the same normals.
#include <gtest/gtest.h>

#include <unistd.h>

#include <array>
#include <fstream>
#include <map>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "versor/scene/animation.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/scene.h"

namespace versor {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string base64(const std::vector<uint8_t>& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const uint32_t n = uint32_t(bytes[i]) << 16 |
                       (i + 1 < bytes.size() ? uint32_t(bytes[i + 1]) << 8 : 0) |
                       (i + 2 < bytes.size() ? uint32_t(bytes[i + 2]) : 0);
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < bytes.size() ? digits[n >> 6 & 63] : '=';
    out += i + 2 < bytes.size() ? digits[n & 63] : '=';
  }
  return out;
}

struct Trs {
  glm::dvec3 t{0.0};
  glm::dquat r{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 s{1.0};
};

struct FileNode {
  const char* name;
  int parent;
  Trs rest;
  bool has_mesh;
};

// Rotation keys (x, y, z, w) at times 0, 1, 2 and translation keys for some nodes.
glm::dquat axis_angle(double degrees, glm::dvec3 axis) {
  return glm::angleAxis(glm::radians(degrees), glm::normalize(axis));
}

const std::array<FileNode, 7> kNodes = {{
    {"mirror parent", -1, {{0.5, 0.0, 0.0}, axis_angle(20, {0, 0, 1}), {-1.0, 1.0, 1.0}}, false},
    {"animated child", 0, {{1.0, 0.5, 0.0}, {1, 0, 0, 0}, {1.0, 1.0, 1.0}}, true},
    {"mirror x", -1, {{-2.0, 0.0, 0.0}, {1, 0, 0, 0}, {-1.0, 1.0, 1.0}}, true},
    {"mirror y", -1, {{0.0, 2.0, 0.0}, {1, 0, 0, 0}, {2.0, -2.0, 2.0}}, true},
    {"mirror z", -1, {{0.0, -2.0, 0.0}, {1, 0, 0, 0}, {1.5, 1.5, -1.5}}, true},
    {"child of mirror z", 4, {{0.0, 0.0, 1.5}, axis_angle(30, {1, 1, 0}), {1.0, 1.0, 1.0}}, true},
    // Hidden at first (scale 0) under the mirrored parent, revealed by its scale animation.
    {"revealed under mirror", 0, {{-1.0, -0.5, 0.5}, {1, 0, 0, 0}, {0.0, 0.0, 0.0}}, true},
}};

// Every node but the parents' children gets a rotation channel; two get translations too.
const double kTimes[3] = {0.0, 1.0, 2.0};
std::array<glm::dquat, 3> rotation_keys(size_t node) {
  const glm::dvec3 axes[7] = {{0, 0, 1}, {1, 2, 0}, {0, 1, 1}, {1, 0, 0},
                              {1, 1, 1}, {0, 1, 0}, {1, 0, 1}};
  return {axis_angle(10.0 * double(node), axes[node]),
          axis_angle(70.0 + 5.0 * double(node), axes[node]), axis_angle(140.0, axes[node])};
}
std::array<glm::dvec3, 3> translation_keys(size_t node) {
  const glm::dvec3 rest = kNodes[node].rest.t;
  return {rest, rest + glm::dvec3(0.3, -0.2, 0.4), rest + glm::dvec3(-0.5, 0.1, 0.2)};
}
bool animates_translation(size_t node) {
  return node == 1 || node == 4;
}
// The revealed node's scale: 0 at the first key, then full size.
bool animates_scale(size_t node) {
  return node == 6;
}
std::array<glm::dvec3, 3> scale_keys(size_t) {
  return {glm::dvec3(0.0), glm::dvec3(1.0), glm::dvec3(1.25)};
}

// A tetrahedron with a vertex per face corner, so that UVs and normals are per face.
const glm::vec3 kCorners[4] = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
const int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

template <class T>
void append(std::vector<uint8_t>& bytes, const T& value) {
  const auto* p = reinterpret_cast<const uint8_t*>(&value);
  bytes.insert(bytes.end(), p, p + sizeof(T));
}

fs::path write_file() {
  std::vector<uint8_t> bytes;
  json accessors = json::array(), views = json::array();
  const auto add_view = [&](size_t start, int count, const char* type, json extra = {}) {
    views.push_back({{"buffer", 0}, {"byteOffset", start}, {"byteLength", bytes.size() - start}});
    json a = {{"bufferView", views.size() - 1},
              {"componentType", 5126},
              {"count", count},
              {"type", type}};
    for (auto it = extra.begin(); it != extra.end(); ++it) a[it.key()] = it.value();
    accessors.push_back(a);
    return int(accessors.size() - 1);
  };
  size_t start = bytes.size();
  for (const auto& face : kFaces)
    for (int c : face) append(bytes, kCorners[c]);
  const int position = add_view(start, 12, "VEC3", {{"min", {0, 0, 0}}, {"max", {1, 2, 3}}});
  start = bytes.size();
  for (int f = 0; f < 4; ++f) {
    append(bytes, glm::vec2(0, 0));
    append(bytes, glm::vec2(1, 0));
    append(bytes, glm::vec2(0, 1));
  }
  const int uv = add_view(start, 12, "VEC2");
  start = bytes.size();
  for (double t : kTimes) append(bytes, float(t));
  const int times = add_view(start, 3, "SCALAR", {{"min", {0.0}}, {"max", {2.0}}});

  json nodes = json::array(), channels = json::array(), samplers = json::array(),
       roots = json::array();
  for (size_t n = 0; n < kNodes.size(); ++n) {
    const Trs& r = kNodes[n].rest;
    json node = {{"name", kNodes[n].name},
                 {"translation", {r.t.x, r.t.y, r.t.z}},
                 {"rotation", {r.r.x, r.r.y, r.r.z, r.r.w}},
                 {"scale", {r.s.x, r.s.y, r.s.z}}};
    if (kNodes[n].has_mesh) node["mesh"] = 0;
    json children = json::array();
    for (size_t c = 0; c < kNodes.size(); ++c)
      if (kNodes[c].parent == int(n)) children.push_back(c);
    if (!children.empty()) node["children"] = children;
    if (kNodes[n].parent < 0) roots.push_back(n);
    nodes.push_back(node);
    start = bytes.size();
    for (const glm::dquat& q : rotation_keys(n))
      append(bytes, glm::vec4(float(q.x), float(q.y), float(q.z), float(q.w)));
    samplers.push_back({{"input", times}, {"output", add_view(start, 3, "VEC4")}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", n}, {"path", "rotation"}}}});
    if (animates_scale(n)) {
      start = bytes.size();
      for (const glm::dvec3& k : scale_keys(n)) append(bytes, glm::vec3(k));
      samplers.push_back({{"input", times}, {"output", add_view(start, 3, "VEC3")}});
      channels.push_back(
          {{"sampler", samplers.size() - 1}, {"target", {{"node", n}, {"path", "scale"}}}});
    }
    if (!animates_translation(n)) continue;
    start = bytes.size();
    for (const glm::dvec3& t : translation_keys(n)) append(bytes, glm::vec3(t));
    samplers.push_back({{"input", times}, {"output", add_view(start, 3, "VEC3")}});
    channels.push_back(
        {{"sampler", samplers.size() - 1}, {"target", {{"node", n}, {"path", "translation"}}}});
  }
  const json gltf = {
      {"asset", {{"version", "2.0"}}},
      {"buffers",
       {{{"byteLength", bytes.size()},
         {"uri", "data:application/octet-stream;base64," + base64(bytes)}}}},
      {"bufferViews", views},
      {"accessors", accessors},
      {"meshes",
       {{{"primitives", {{{"attributes", {{"POSITION", position}, {"TEXCOORD_0", uv}}}}}}}}},
      {"nodes", nodes},
      {"animations", {{{"channels", channels}, {"samplers", samplers}}}},
      {"scenes", {{{"nodes", roots}}}}};
  const fs::path file = fs::temp_directory_path() /
                        ("versor-animated-mirrors-" + std::to_string(::getpid()) + ".gltf");
  std::ofstream(file) << gltf.dump();
  return file;
}

// glTF's world matrix of `node` at `time` (a key time or between keys), from the TRS above.
glm::dmat4 world_matrix(size_t node, double time) {
  const size_t k = time >= 1.0 ? 1 : 0;
  const double u = std::clamp(time - double(k), 0.0, 1.0);
  Trs trs = kNodes[node].rest;
  const auto r = rotation_keys(node);
  trs.r = glm::slerp(r[k], r[k + 1], u);
  if (animates_translation(node)) {
    const auto t = translation_keys(node);
    trs.t = glm::mix(t[k], t[k + 1], u);
  }
  if (animates_scale(node)) {
    const auto sk = scale_keys(node);
    trs.s = glm::mix(sk[k], sk[k + 1], u);
  }
  const glm::dmat4 local = glm::translate(glm::dmat4(1.0), trs.t) * glm::mat4_cast(trs.r) *
                           glm::scale(glm::dmat4(1.0), trs.s);
  const int parent = kNodes[node].parent;
  return parent >= 0 ? world_matrix(size_t(parent), time) * local : local;
}

TEST(AnimatedMirrors, MirroredNodesKeepTheirMirrorWhenAnimated) {
  const fs::path file = write_file();
  Scene scene = import_gltf(file);
  fs::remove(file);
  ASSERT_EQ(scene.instances.size(), 6u);
  size_t mirrored = 0, hidden = 0;
  for (double time : {0.0, 0.4, 1.0, 1.7}) {
    pose_scene(scene, 0, float(time), /*loop=*/false);
    for (const Instance& instance : scene.instances) {
      const Node& node = scene.nodes[size_t(instance.node)];
      size_t file_node = 0;
      while (std::string(kNodes[file_node].name) != node.name) ++file_node;
      const glm::dmat4 world = world_matrix(file_node, time);
      if (glm::determinant(glm::dmat3(world)) == 0.0) {
        // Hidden (scale 0): drawn as a point.
        EXPECT_LT(instance.node_to_world.scale, 1e-9f) << node.name << " at " << time << " s";
        ++hidden;
        continue;
      }
      const bool reflects = glm::determinant(glm::dmat3(world)) < 0.0;
      EXPECT_EQ(node.mirrored, reflects) << node.name;
      mirrored += node.mirrored;
      const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(glm::dmat3(world)));
      const Mesh& mesh = scene.meshes[instance.mesh];
      float worst_position = 0.0f, worst_normal = 0.0f;
      for (size_t v = 0; v < mesh.vertex_count(); ++v) {
        // The drawn mesh of a mirrored node is the file's reflected in x (mirrored_x).
        const vec3 reflect = node.mirrored ? vec3(-1, 1, 1) : vec3(1);
        const glm::dvec3 file_position = glm::dvec3(mesh.positions[v] * reflect);
        const glm::dvec3 file_normal = glm::dvec3(mesh.tangent_frames[v].normal() * reflect);
        const vec3 expected = vec3(world * glm::dvec4(file_position, 1.0));
        const vec3 expected_normal = vec3(glm::normalize(normal_matrix * file_normal));
        const vec3 actual = instance.node_to_world.apply_point(mesh.positions[v]);
        const vec3 actual_normal = instance.node_to_world.apply_direction(mesh.tangent_frames[v].normal());
        const float error = glm::length(actual - expected);
        worst_position = std::isnan(error) ? INFINITY : std::max(worst_position, error);
        const float angle =
            glm::degrees(std::atan2(glm::length(glm::cross(actual_normal, expected_normal)),
                                    glm::dot(actual_normal, expected_normal)));
        worst_normal = std::isnan(angle) ? INFINITY : std::max(worst_normal, angle);
      }
      EXPECT_LT(worst_position, 1e-5f) << node.name << " at " << time << " s";
      EXPECT_LT(worst_normal, 0.01f) << node.name << " at " << time << " s";
    }
  }
  // Every instance's world reflects (one mirror on each path), but the revealed node's while it
  // is hidden at 0 s.
  EXPECT_EQ(hidden, 1u);
  EXPECT_EQ(mirrored, 6u * 4u - 1u);
}

}  // namespace
}  // namespace versor
