#include "versor/scene/gltf_import.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <tiny_gltf.h>

#include "gltf_accessors.h"
#include "gltf_animation.h"
#include "gltf_extensions.h"
#include "gltf_loader.h"
#include "versor/error.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

// ---- transforms ----

bool finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

glm::dmat4 local_matrix(const tinygltf::Node& node, const std::string& where) {
  if (!node.matrix.empty()) {
    if (node.matrix.size() != 16) throw Error(where + ": matrix must have 16 numbers");
    glm::dmat4 m;
    for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = node.matrix[i];
    if (!finite(m)) throw Error(where + ": matrix is not finite");
    return m;
  }
  glm::dvec3 t(0.0), s(1.0);
  glm::dquat r(1.0, 0.0, 0.0, 0.0);
  if (!node.translation.empty()) {
    if (node.translation.size() != 3) throw Error(where + ": translation must have 3 numbers");
    t = glm::dvec3(node.translation[0], node.translation[1], node.translation[2]);
  }
  if (!node.rotation.empty()) {
    if (node.rotation.size() != 4) throw Error(where + ": rotation must have 4 numbers");
    r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    const double length = glm::length(r);
    if (!std::isfinite(length) || length < 1e-6)
      throw Error(where + ": rotation is not a unit quaternion");
    r /= length;
  }
  if (!node.scale.empty()) {
    if (node.scale.size() != 3) throw Error(where + ": scale must have 3 numbers");
    s = glm::dvec3(node.scale[0], node.scale[1], node.scale[2]);
  }
  const glm::dmat4 m =
      glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  if (!finite(m)) throw Error(where + ": translation, rotation or scale is not finite");
  return m;
}

struct Decomposed {
  Spatial spatial;
  bool mirrored = false;
  float scale_deviation = 0.0f;
  float shear = 0.0f;
  bool singular = false;
};

// The nearest spatial to an affine matrix (see gltf_import.h), with the mirror split off in x.
Decomposed decompose(const glm::dmat4& m) {
  Decomposed d;
  glm::dmat3 a(m);
  const double det = glm::determinant(a);
  if (!(std::abs(det) > 1e-30)) {
    d.singular = true;
    return d;
  }
  if (det < 0.0) {
    d.mirrored = true;
    a[0] = -a[0];  // m * diag(-1, 1, 1): the reflection moves into the mesh
  }
  glm::dvec3 axis_scale(glm::length(a[0]), glm::length(a[1]), glm::length(a[2]));
  const double uniform = std::cbrt(axis_scale.x * axis_scale.y * axis_scale.z);
  for (int i = 0; i < 3; ++i)
    d.scale_deviation = std::max(d.scale_deviation, float(std::abs(axis_scale[i] / uniform - 1.0)));
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      d.shear =
          std::max(d.shear, float(std::abs(glm::dot(a[i] / axis_scale[i], a[j] / axis_scale[j]))));
    }
  }
  // Polar decomposition by Newton iteration: R <- (R + R^-T) / 2 converges to the rotation
  // nearest to a (in Frobenius norm), shear and all.
  glm::dmat3 r = a / uniform;
  for (int i = 0; i < 20; ++i) r = 0.5 * (r + glm::transpose(glm::inverse(r)));
  d.spatial.rotation = glm::normalize(quat(glm::quat_cast(r)));
  d.spatial.position = vec3(m[3]);
  d.spatial.scale = float(uniform);
  return d;
}

// A node's local transform as translation, rotation and per-axis scale, what animation channels
// replace: the node's own TRS, or its matrix decomposed (glTF does not animate matrix nodes).
NodeTransform rest_transform(const tinygltf::Node& node, const std::string& where) {
  NodeTransform rest;
  if (!node.matrix.empty()) {
    const glm::dmat4 m = local_matrix(node, where);
    const Decomposed d = decompose(m);
    rest.translation = vec3(m[3]);
    rest.rotation = d.spatial.rotation;
    rest.scale = vec3(float(glm::length(glm::dvec3(m[0]))), float(glm::length(glm::dvec3(m[1]))),
                      float(glm::length(glm::dvec3(m[2]))));
    if (d.mirrored) rest.scale.x = -rest.scale.x;  // decompose split the mirror off in x
    return rest;
  }
  if (node.translation.size() == 3)
    rest.translation =
        vec3(float(node.translation[0]), float(node.translation[1]), float(node.translation[2]));
  if (node.rotation.size() == 4)
    rest.rotation = glm::normalize(quat(float(node.rotation[3]), float(node.rotation[0]),
                                        float(node.rotation[1]), float(node.rotation[2])));
  if (node.scale.size() == 3)
    rest.scale = vec3(float(node.scale[0]), float(node.scale[1]), float(node.scale[2]));
  return rest;
}

// The skins: joints as scene nodes, inverse bind matrices as spatials (what a spatial cannot hold
// is reported like a node's transform, or refused).
std::vector<Skin> import_skins(const tinygltf::Model& model, const std::vector<int>& scene_node,
                               const ImportOptions& options, ImportReport& report,
                               const std::string& where_file) {
  std::vector<Skin> skins;
  for (size_t i = 0; i < model.skins.size(); ++i) {
    const tinygltf::Skin& s = model.skins[i];
    Skin skin;
    skin.name = s.name.empty() ? "skin " + std::to_string(i) : s.name;
    const std::string where = where_file + ": skin '" + skin.name + "'";
    if (s.joints.empty()) throw Error(where + " has no joints");
    for (int joint : s.joints) {
      if (joint < 0 || size_t(joint) >= scene_node.size())
        throw Error(where + ": joint " + std::to_string(joint) + " is not a node of the file");
      if (scene_node[size_t(joint)] < 0)
        throw Error(where + ": joint node " + std::to_string(joint) + " is not in the scene");
      skin.joints.push_back(scene_node[size_t(joint)]);
    }
    std::vector<glm::mat4> inverse_bind(s.joints.size(), glm::mat4(1.0f));
    if (s.inverseBindMatrices >= 0) {
      inverse_bind =
          gltf::read_mat4(model, s.inverseBindMatrices, where + " inverse bind matrices");
      if (inverse_bind.size() < s.joints.size()) {
        throw Error(where + ": " + std::to_string(inverse_bind.size()) +
                    " inverse bind matrices for " + std::to_string(s.joints.size()) + " joints");
      }
    }
    for (size_t j = 0; j < s.joints.size(); ++j) {
      const Decomposed d = decompose(glm::dmat4(inverse_bind[j]));
      const std::string joint_where = where + ", joint " + std::to_string(j);
      if (d.singular) throw Error(joint_where + ": the inverse bind matrix is singular");
      if (d.mirrored || d.scale_deviation > 1e-4f || d.shear > 1e-4f) {
        if (options.unrepresentable == UnrepresentableTransform::refuse) {
          throw Error(joint_where + ": the inverse bind matrix mirrors or has non-uniform scale " +
                      "or shear, which a spatial cannot hold");
        }
        report.transforms.push_back(TransformIssue{skin.name + " joint " + std::to_string(j),
                                                   d.scale_deviation, d.shear, true});
      }
      skin.inverse_bind.push_back(d.spatial);
    }
    skins.push_back(std::move(skin));
  }
  return skins;
}

// ---- EXT_mesh_gpu_instancing ----

// The node's copies as local matrices (TRANSLATION, ROTATION, SCALE), or none.
std::vector<glm::dmat4> instancing_copies(const tinygltf::Model& model, const tinygltf::Node& node,
                                          const std::string& where) {
  const auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
  if (ext == node.extensions.end()) return {};
  const std::string at = where + ": EXT_mesh_gpu_instancing";
  if (!ext->second.IsObject() || !ext->second.Has("attributes") ||
      !ext->second.Get("attributes").IsObject())
    throw Error(at + " has no attributes object");
  const tinygltf::Value& attributes = ext->second.Get("attributes");
  const auto accessor = [&](const char* name) {
    if (!attributes.Has(name)) return -1;
    if (!attributes.Get(name).IsInt()) throw Error(at + " " + name + " must be an accessor index");
    return attributes.Get(name).GetNumberAsInt();
  };
  std::vector<vec3> translations, scales;
  std::vector<vec4> rotations;
  if (int a = accessor("TRANSLATION"); a >= 0)
    translations = gltf::read_positions(model, a, at + " TRANSLATION");
  if (int a = accessor("ROTATION"); a >= 0)
    rotations = gltf::read_rotations(model, a, at + " ROTATION");
  if (int a = accessor("SCALE"); a >= 0) scales = gltf::read_positions(model, a, at + " SCALE");
  size_t count = std::max({translations.size(), rotations.size(), scales.size()});
  for (size_t n : {translations.size(), rotations.size(), scales.size()}) {
    if (n != 0 && n != count)
      throw Error(at + ": TRANSLATION, ROTATION and SCALE have different counts");
  }
  if (count == 0) throw Error(at + " has no TRANSLATION, ROTATION or SCALE");
  std::vector<glm::dmat4> copies(count);
  for (size_t k = 0; k < count; ++k) {
    glm::dquat r(1.0, 0.0, 0.0, 0.0);
    if (!rotations.empty()) {
      const vec4 q = rotations[k];
      r = glm::dquat(q.w, q.x, q.y, q.z);
      const double length = glm::length(r);
      if (!(length > 1e-6))
        throw Error(at + ": rotation " + std::to_string(k) + " is not a unit quaternion");
      r /= length;
    }
    const glm::dvec3 t = translations.empty() ? glm::dvec3(0.0) : glm::dvec3(translations[k]);
    const glm::dvec3 s = scales.empty() ? glm::dvec3(1.0) : glm::dvec3(scales[k]);
    copies[k] =
        glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  }
  return copies;
}

// ---- materials and textures ----

Wrap wrap_of(int mode) {
  switch (mode) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return Wrap::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return Wrap::mirrored_repeat;
    default:
      return Wrap::repeat;
  }
}

// A texture reference with its KHR_texture_transform (whose texCoord overrides the reference's).
template <class Info>
TextureRef texture_ref(const Info& info) {
  TextureRef ref{info.index, uint32_t(std::max(0, info.texCoord)), {}};
  const auto ext = info.extensions.find("KHR_texture_transform");
  if (info.index < 0 || ext == info.extensions.end() || !ext->second.IsObject()) return ref;
  const tinygltf::Value& t = ext->second;
  const auto pair = [&](const char* key, vec2& out) {
    if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2) return;
    out = vec2(float(t.Get(key).Get(0).GetNumberAsDouble()),
               float(t.Get(key).Get(1).GetNumberAsDouble()));
  };
  pair("offset", ref.transform.offset);
  pair("scale", ref.transform.scale);
  if (t.Has("rotation") && t.Get("rotation").IsNumber())
    ref.transform.rotation = float(t.Get("rotation").GetNumberAsDouble());
  if (t.Has("texCoord") && t.Get("texCoord").IsInt())
    ref.uv_set = uint32_t(std::max(0, t.Get("texCoord").GetNumberAsInt()));
  return ref;
}

// A textureInfo that tinygltf leaves as a generic value (inside a material extension).
TextureRef texture_ref(const tinygltf::Value& v) {
  tinygltf::TextureInfo info;
  if (!v.IsObject()) return texture_ref(info);
  if (v.Has("index") && v.Get("index").IsInt()) info.index = v.Get("index").GetNumberAsInt();
  if (v.Has("texCoord") && v.Get("texCoord").IsInt())
    info.texCoord = v.Get("texCoord").GetNumberAsInt();
  if (v.Has("extensions") && v.Get("extensions").IsObject()) {
    const tinygltf::Value& extensions = v.Get("extensions");
    for (const std::string& key : extensions.Keys()) info.extensions[key] = extensions.Get(key);
  }
  return texture_ref(info);
}

// KHR_materials_anisotropy: strength, rotation and the direction texture.
void read_anisotropy(const tinygltf::Material& m, Material& out) {
  const auto ext = m.extensions.find("KHR_materials_anisotropy");
  if (ext == m.extensions.end() || !ext->second.IsObject()) return;
  const tinygltf::Value& a = ext->second;
  if (a.Has("anisotropyStrength") && a.Get("anisotropyStrength").IsNumber())
    out.anisotropy_strength = float(a.Get("anisotropyStrength").GetNumberAsDouble());
  if (a.Has("anisotropyRotation") && a.Get("anisotropyRotation").IsNumber())
    out.anisotropy_rotation = float(a.Get("anisotropyRotation").GetNumberAsDouble());
  if (a.Has("anisotropyTexture")) out.anisotropy_texture = texture_ref(a.Get("anisotropyTexture"));
}

// glTF's metallic-roughness material as it is, plus the chapter's Phong terms for the same
// surface (for --shading phong): shininess 2 / roughness^4 - 2 (the Blinn-Phong exponent with the
// same highlight width as a GGX lobe of that roughness), clamped to [2, 256]; specular strength
// 0.04 for dielectrics rising to 0.5 for metals, scaled down by roughness.
Material material_from_gltf(const tinygltf::Material& m, size_t index) {
  Material out;
  out.name = m.name.empty() ? "material " + std::to_string(index) : m.name;
  const auto& pbr = m.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4) {
    out.base_color = vec3(float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                          float(pbr.baseColorFactor[2]));
    out.opacity = float(pbr.baseColorFactor[3]);
  }
  out.base_color_texture = texture_ref(pbr.baseColorTexture);
  out.metallic = float(pbr.metallicFactor);
  out.roughness = float(pbr.roughnessFactor);
  out.metallic_roughness_texture = texture_ref(pbr.metallicRoughnessTexture);
  out.normal_texture = texture_ref(m.normalTexture);
  out.normal_scale = float(m.normalTexture.scale);
  out.occlusion_texture = texture_ref(m.occlusionTexture);
  out.occlusion_strength = float(m.occlusionTexture.strength);
  if (m.emissiveFactor.size() == 3) {
    out.emissive =
        vec3(float(m.emissiveFactor[0]), float(m.emissiveFactor[1]), float(m.emissiveFactor[2]));
  }
  if (const auto ext = m.extensions.find("KHR_materials_emissive_strength");
      ext != m.extensions.end() && ext->second.Has("emissiveStrength") &&
      ext->second.Get("emissiveStrength").IsNumber()) {
    out.emissive *= float(ext->second.Get("emissiveStrength").GetNumberAsDouble());
  }
  out.emissive_texture = texture_ref(m.emissiveTexture);
  out.alpha_mode = m.alphaMode == "MASK"    ? AlphaMode::mask
                   : m.alphaMode == "BLEND" ? AlphaMode::blend
                                            : AlphaMode::opaque;
  out.alpha_cutoff = float(m.alphaCutoff);
  read_anisotropy(m, out);
  const float roughness = glm::clamp(out.roughness, 0.05f, 1.0f);
  const float metallic = glm::clamp(out.metallic, 0.0f, 1.0f);
  out.shininess = glm::clamp(2.0f / std::pow(roughness, 4.0f) - 2.0f, 2.0f, 256.0f);
  out.specular =
      glm::mix(0.04f, 0.5f, metallic) * (1.0f - 0.7f * roughness) + 0.1f * (1.0f - roughness);
  out.double_sided = m.doubleSided;
  return out;
}

// ---- primitives ----

std::vector<uint32_t> triangle_list(const tinygltf::Model& model, const tinygltf::Primitive& p,
                                    size_t vertex_count, const std::string& where) {
  std::vector<uint32_t> order;
  if (p.indices >= 0) {
    order = gltf::read_indices(model, p.indices, where + " indices");
  } else {
    order.resize(vertex_count);
    for (size_t i = 0; i < vertex_count; ++i) order[i] = uint32_t(i);
  }
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  std::vector<uint32_t> list;
  switch (mode) {
    case TINYGLTF_MODE_TRIANGLES:
      list = std::move(order);
      break;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      for (size_t i = 2; i < order.size(); ++i) {
        const bool odd = (i % 2) == 1;  // every other triangle is wound the other way
        list.insert(list.end(),
                    {order[i - 2], odd ? order[i] : order[i - 1], odd ? order[i - 1] : order[i]});
      }
      break;
    case TINYGLTF_MODE_TRIANGLE_FAN:
      for (size_t i = 2; i < order.size(); ++i)
        list.insert(list.end(), {order[0], order[i - 1], order[i]});
      break;
    default: {
      static const char* names[] = {"POINTS", "LINES", "LINE_LOOP", "LINE_STRIP"};
      throw Error(where + ": mode " + (mode >= 0 && mode < 4 ? names[mode] : std::to_string(mode)) +
                  " is not supported; Versor draws triangles only");
    }
  }
  if (list.size() % 3 != 0) {
    throw Error(where + ": " + std::to_string(list.size()) +
                " indices do not make whole triangles");
  }
  return list;
}

bool points_or_lines(int mode) {
  return mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE ||
         mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP;
}

int attribute(const tinygltf::Primitive& p, const char* name) {
  const auto it = p.attributes.find(name);
  return it == p.attributes.end() ? -1 : it->second;
}

// A POINTS or LINES / LINE_LOOP / LINE_STRIP primitive: positions, colours and a point or
// segment list (loops closed, strips unrolled), indices checked against the positions.
PointsOrLines read_points_or_lines(const tinygltf::Model& model, const tinygltf::Primitive& p,
                                   const std::string& where) {
  PointsOrLines out;
  out.name = where;
  const int position = attribute(p, "POSITION");
  if (position < 0) throw Error(where + " has no POSITION");
  out.positions = gltf::read_positions(model, position, where + " POSITION");
  if (int a = attribute(p, "COLOR_0"); a >= 0) {
    out.colors = gltf::read_color(model, a, where + " COLOR_0");
    if (out.colors.size() != out.positions.size())
      throw Error(where + ": COLOR_0 has " + std::to_string(out.colors.size()) + " values for " +
                  std::to_string(out.positions.size()) + " positions");
  }
  std::vector<uint32_t> order;
  if (p.indices >= 0) {
    order = gltf::read_indices(model, p.indices, where + " indices");
  } else {
    order.resize(out.positions.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t(i);
  }
  for (size_t i = 0; i < order.size(); ++i) {
    if (order[i] >= out.positions.size())
      throw Error(where + ": index " + std::to_string(i) + " is " + std::to_string(order[i]) +
                  ", out of range for " + std::to_string(out.positions.size()) + " vertices");
  }
  switch (p.mode) {
    case TINYGLTF_MODE_POINTS:
      out.kind = PrimitiveKind::points;
      out.indices = std::move(order);
      break;
    case TINYGLTF_MODE_LINE:
      out.kind = PrimitiveKind::lines;
      out.indices = std::move(order);
      out.indices.resize(out.indices.size() / 2 * 2);  // a lone last index makes no segment
      break;
    default:  // LINE_STRIP, LINE_LOOP
      out.kind = PrimitiveKind::lines;
      for (size_t i = 1; i < order.size(); ++i)
        out.indices.insert(out.indices.end(), {order[i - 1], order[i]});
      if (p.mode == TINYGLTF_MODE_LINE_LOOP && order.size() > 2)
        out.indices.insert(out.indices.end(), {order.back(), order.front()});
      break;
  }
  return out;
}

VertexStreams read_streams(const tinygltf::Model& model, const tinygltf::Primitive& p,
                           const std::string& where, int tangent_uv_set) {
  VertexStreams s;
  s.name = where;
  const int position = attribute(p, "POSITION");
  if (position < 0) throw Error(where + " has no POSITION");
  s.positions = gltf::read_positions(model, position, where + " POSITION");
  if (int a = attribute(p, "NORMAL"); a >= 0)
    s.normals = gltf::read_directions(model, a, where + " NORMAL");
  if (int a = attribute(p, "TANGENT"); a >= 0)
    s.tangents = gltf::read_tangents(model, a, where + " TANGENT");
  for (size_t set = 0; set < kUvSetCount; ++set) {
    const std::string name = uv_set_name(set);
    if (int a = attribute(p, name.c_str()); a >= 0)
      s.uv_sets[set] = gltf::read_uv(model, a, where + " " + name);
  }
  if (int a = attribute(p, "COLOR_0"); a >= 0)
    s.colors = gltf::read_color(model, a, where + " COLOR_0");
  if (int a = attribute(p, "JOINTS_0"); a >= 0)
    s.joints = gltf::read_joints(model, a, where + " JOINTS_0");
  if (int a = attribute(p, "WEIGHTS_0"); a >= 0)
    s.weights = gltf::read_weights(model, a, where + " WEIGHTS_0");
  if (int a = attribute(p, "JOINTS_1"); a >= 0)
    s.joints1 = gltf::read_joints(model, a, where + " JOINTS_1");
  if (int a = attribute(p, "WEIGHTS_1"); a >= 0)
    s.weights1 = gltf::read_weights(model, a, where + " WEIGHTS_1");
  if (s.joints.empty() != s.weights.empty())
    throw Error(where + ": JOINTS_0 and WEIGHTS_0 must come together");
  // Morph targets: POSITION, NORMAL and TANGENT deltas (others, such as TEXCOORD_n, are not
  // morphed and are reported by the caller).
  for (size_t k = 0; k < p.targets.size(); ++k) {
    MorphTarget target;
    const std::string at = where + " morph target " + std::to_string(k);
    for (const auto& [name, accessor] : p.targets[k]) {
      if (name == "POSITION")
        target.positions = gltf::read_position_deltas(model, accessor, at + " POSITION");
      else if (name == "NORMAL")
        target.normals = gltf::read_directions(model, accessor, at + " NORMAL");
      else if (name == "TANGENT")
        target.tangents = gltf::read_directions(model, accessor, at + " TANGENT");
    }
    s.targets.push_back(std::move(target));
  }
  s.indices = triangle_list(model, p, s.positions.size(), where);
  s.tangent_uv_set = tangent_uv_set;
  if (tangent_uv_set > 0 && size_t(tangent_uv_set) < kUvSetCount &&
      s.uv_sets[size_t(tangent_uv_set)].empty())
    s.tangent_uv_set = 0;
  return s;
}

}  // namespace

Scene import_gltf(const fs::path& file, const ImportOptions& options, ImportReport* report_out) {
  ImportReport report;
  const std::string where_file = file.string();
  tinygltf::Model model = gltf::load_model(file, options.decode_images, report.warnings);
  if (std::string warning = gltf::undrawn_extensions_warning(where_file, model.extensionsUsed);
      !warning.empty())
    report.warnings.push_back(std::move(warning));

  Scene scene;
  scene.name = file.stem().string();

  // Images, samplers, textures, materials.
  for (size_t i = 0; i < model.images.size(); ++i) {
    const tinygltf::Image& image = model.images[i];
    ImageData data;
    data.name = !image.uri.empty() && image.uri.rfind("data:", 0) != 0 ? image.uri
                : !image.name.empty()                                  ? image.name
                                      : "image " + std::to_string(i);
    if (image.image.empty()) {
      throw Error(where_file + ": image " + std::to_string(i) + " ('" + data.name +
                  "') has no data");
    }
    if (options.decode_images) {
      data.width = uint32_t(image.width);
      data.height = uint32_t(image.height);
      data.rgba = image.image;
    } else {
      data.encoded = image.image;
    }
    scene.images.push_back(std::move(data));
  }
  for (const tinygltf::Sampler& s : model.samplers) {
    Sampler out;
    out.mag = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::nearest : Filter::linear;
    out.min = (s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ||
               s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
               s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR)
                  ? Filter::nearest
                  : Filter::linear;
    out.mipmaps = s.minFilter != TINYGLTF_TEXTURE_FILTER_NEAREST &&
                  s.minFilter != TINYGLTF_TEXTURE_FILTER_LINEAR;
    out.mip = (s.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
               s.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST)
                  ? Filter::nearest
                  : Filter::linear;
    out.wrap_u = wrap_of(s.wrapS);
    out.wrap_v = wrap_of(s.wrapT);
    scene.samplers.push_back(out);
  }
  for (size_t i = 0; i < model.textures.size(); ++i) {
    const tinygltf::Texture& t = model.textures[i];
    if (t.source < 0 || size_t(t.source) >= scene.images.size()) {
      throw Error(where_file + ": texture " + std::to_string(i) + " has no usable image source");
    }
    if (t.sampler >= 0 && size_t(t.sampler) >= scene.samplers.size()) {
      throw Error(where_file + ": texture " + std::to_string(i) + " refers to missing sampler " +
                  std::to_string(t.sampler));
    }
    scene.textures.push_back(Texture{uint32_t(t.source), t.sampler});
  }
  for (size_t i = 0; i < model.materials.size(); ++i) {
    Material material = material_from_gltf(model.materials[i], i);
    for (const auto& [name, ref] : textures_of(material)) {
      if (ref->texture >= 0 && ref->uv_set > kMaxUvSet) {
        throw Error(where_file + ": material " + std::to_string(i) + "'s " + name +
                    " texture samples " + uv_set_name(ref->uv_set) +
                    "; Versor reads TEXCOORD_0 to " + uv_set_name(kMaxUvSet));
      }
    }
    scene.materials.push_back(std::move(material));
  }
  scene.shading = ShadingModel::pbr;
  const auto default_material = [&]() {
    for (size_t i = 0; i < scene.materials.size(); ++i) {
      if (scene.materials[i].name == "default (glTF)") return uint32_t(i);
    }
    Material m;
    m.name = "default (glTF)";
    m.base_color = vec3(1.0f);
    m.metallic = 1.0f;  // glTF: the default material is metallicFactor 1, roughnessFactor 1
    m.roughness = 1.0f;
    m.specular = 0.1f;
    m.shininess = 8.0f;
    scene.materials.push_back(m);
    return uint32_t(scene.materials.size() - 1);
  };

  // Meshes: one Scene mesh per primitive.
  size_t total_primitives = 0, done_primitives = 0;
  for (const tinygltf::Mesh& m : model.meshes) total_primitives += m.primitives.size();
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> mesh_draws(
      model.meshes.size());  // (mesh, material)
  std::vector<std::vector<PointsOrLines>> mesh_points(model.meshes.size());
  for (size_t mi = 0; mi < model.meshes.size(); ++mi) {
    const tinygltf::Mesh& m = model.meshes[mi];
    for (size_t pi = 0; pi < m.primitives.size(); ++pi) {
      const tinygltf::Primitive& p = m.primitives[pi];
      const std::string where = where_file + ": mesh '" +
                                (m.name.empty() ? std::to_string(mi) : m.name) + "' primitive " +
                                std::to_string(pi);
      if (p.material >= 0 && size_t(p.material) >= model.materials.size()) {
        throw Error(where + " refers to material " + std::to_string(p.material) +
                    ", which does not exist");
      }
      const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
      if (points_or_lines(mode)) {
        PointsOrLines drawn = read_points_or_lines(model, p, where);
        drawn.name = where.substr(where_file.size() + 2);
        drawn.material = p.material >= 0 ? uint32_t(p.material) : default_material();
        if (!drawn.indices.empty()) mesh_points[mi].push_back(std::move(drawn));
        if (options.progress) options.progress(++done_primitives, total_primitives);
        continue;
      }
      if (mode > TINYGLTF_MODE_TRIANGLE_FAN) {
        report.warnings.push_back(where + ": mode " + std::to_string(mode) +
                                  " is not a glTF primitive mode; the primitive is left out");
        if (options.progress) options.progress(++done_primitives, total_primitives);
        continue;
      }
      for (size_t k = 0; k < p.targets.size(); ++k) {
        for (const auto& [name, accessor] : p.targets[k]) {
          if (name != "POSITION" && name != "NORMAL" && name != "TANGENT")
            report.warnings.push_back(where + ": morph target " + std::to_string(k) + "'s " + name +
                                      " is not morphed (Versor morphs POSITION, NORMAL, TANGENT)");
        }
      }
      if (!p.targets.empty() && p.targets.size() != m.primitives[0].targets.size())
        throw Error(where + " has " + std::to_string(p.targets.size()) +
                    " morph targets, primitive 0 " +
                    std::to_string(m.primitives[0].targets.size()) +
                    " (glTF: every primitive of a mesh has the same number)");
      // Generated tangents follow the UV set the normal texture samples.
      const int uv_set =
          p.material >= 0 ? int(scene.materials[size_t(p.material)].normal_texture.uv_set) : 0;
      PrimitiveReport primitive;
      primitive.name = where.substr(where_file.size() + 2);
      if (p.material >= 0) {
        // The Khronos validator's MESH_PRIMITIVE_TOO_FEW_TEXCOORDS: drawing such a texture with
        // made-up coordinates would be a wrong picture.
        for (const auto& [name, ref] : textures_of(scene.materials[size_t(p.material)])) {
          const std::string attribute_name = uv_set_name(ref->uv_set);
          if (ref->texture >= 0 && !p.attributes.count(attribute_name))
            throw Error(where + ": material " + std::to_string(p.material) + "'s " + name +
                        " texture samples " + attribute_name +
                        ", which the primitive does not have");
        }
      }
      VertexStreams streams = read_streams(model, p, where, uv_set);
      if (!p.targets.empty()) {
        if (!m.weights.empty() && m.weights.size() != p.targets.size())
          throw Error(where + ": the mesh has " + std::to_string(m.weights.size()) +
                      " weights for " + std::to_string(p.targets.size()) + " morph targets");
        streams.target_weights.assign(p.targets.size(), 0.0f);
        for (size_t k = 0; k < m.weights.size(); ++k)
          streams.target_weights[k] = float(m.weights[k]);
      }
      primitive.vertices_in = streams.positions.size();
      primitive.faces_in = streams.indices.size() / 3;
      Mesh mesh;
      try {
        mesh = build_mesh(streams, &primitive.frames);
        if (options.hemisphere)
          primitive.hemisphere = make_hemisphere_consistent(mesh, {options.choose_signs});
      } catch (const Error& e) {
        // Geometry errors (a zero-area triangle's normal, say) name the file and primitive too.
        const std::string message = e.what();
        if (message.rfind(where_file, 0) == 0) throw;
        throw Error(where + ": " + message);
      }
      scene.meshes.push_back(std::move(mesh));
      const uint32_t material = p.material >= 0 ? uint32_t(p.material) : default_material();
      mesh_draws[mi].push_back({uint32_t(scene.meshes.size() - 1), material});
      report.primitives.push_back(std::move(primitive));
      if (options.progress) options.progress(++done_primitives, total_primitives);
    }
  }

  // The node hierarchy: world matrices in double precision from the scene's roots, then the
  // nearest spatials.
  const size_t node_count = model.nodes.size();
  std::vector<int> parent(node_count, -1);
  for (size_t n = 0; n < node_count; ++n) {
    for (int child : model.nodes[n].children) {
      if (child < 0 || size_t(child) >= node_count) {
        throw Error(where_file + ": node " + std::to_string(n) + " has child " +
                    std::to_string(child) + ", which does not exist");
      }
      if (parent[child] >= 0 || size_t(child) == n) {
        throw Error(where_file + ": node " + std::to_string(child) +
                    " has more than one parent (the hierarchy must be a tree)");
      }
      parent[child] = int(n);
    }
  }
  // A cycle (a node its own ancestor) shows as a parent chain that never ends.
  for (size_t n = 0; n < node_count; ++n) {
    size_t steps = 0;
    for (int at = parent[n]; at >= 0; at = parent[at]) {
      if (++steps > node_count || size_t(at) == n) {
        throw Error(where_file + ": node " + std::to_string(n) +
                    " is its own ancestor (the hierarchy has a cycle)");
      }
    }
  }
  std::vector<int> roots;
  // The glTF validator calls this UNRESOLVED_REFERENCE: "scene" must name one of "scenes".
  if (model.defaultScene >= 0 && size_t(model.defaultScene) >= model.scenes.size())
    throw Error(where_file + ": \"scene\" is " + std::to_string(model.defaultScene) +
                ", but the file has " +
                (model.scenes.empty() ? std::string("no scenes")
                                      : std::to_string(model.scenes.size()) + " scene(s)"));
  if (options.gltf_scene > 0 &&
      size_t(options.gltf_scene) >= std::max<size_t>(model.scenes.size(), 1))
    throw Error(where_file + " has " + std::to_string(model.scenes.size()) +
                " scene(s); there is no scene " + std::to_string(options.gltf_scene));
  if (!model.scenes.empty()) {
    const int which = options.gltf_scene >= 0   ? options.gltf_scene
                      : model.defaultScene >= 0 ? model.defaultScene
                                                : 0;
    if (size_t(which) >= model.scenes.size())
      throw Error(where_file + ": default scene " + std::to_string(which) + " does not exist");
    for (int root : model.scenes[which].nodes) {
      if (root < 0 || size_t(root) >= node_count)
        throw Error(where_file + ": scene root " + std::to_string(root) + " does not exist");
      if (parent[root] >= 0)
        throw Error(where_file + ": scene root " + std::to_string(root) + " is also a child");
      roots.push_back(root);
    }
  } else {
    for (size_t n = 0; n < node_count; ++n) {
      if (parent[n] < 0) roots.push_back(int(n));
    }
  }

  std::map<uint32_t, uint32_t> mirrored_mesh;  // mesh -> its mirrored copy
  std::vector<int> scene_node(node_count, -1);
  std::vector<glm::dmat4> world(node_count);
  std::vector<int> stack;
  std::vector<uint8_t> visited(node_count, 0);
  std::vector<uint8_t> hidden_below(node_count, 0);  // a zero scale here or above
  // Depth first in file order: roots and children are pushed in reverse.
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back(*it);
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    if (visited[n]++)
      throw Error(where_file + ": node " + std::to_string(n) + " is reached twice (a cycle)");
    const tinygltf::Node& node = model.nodes[n];
    const std::string where =
        where_file + ": node '" + (node.name.empty() ? std::to_string(n) : node.name) + "'";
    world[n] = (parent[n] >= 0 ? world[parent[n]] : glm::dmat4(1.0)) * local_matrix(node, where);
    const Decomposed d = decompose(world[n]);
    Node out;
    out.name = node.name.empty() ? "node " + std::to_string(n) : node.name;
    out.parent = parent[n] >= 0 ? scene_node[parent[n]] : -1;
    out.rest = rest_transform(node, where);
    out.pose = out.rest;
    // A zero scale hides a node and everything below it (files do this on purpose, often to
    // show the node later by animating its scale): it is kept, with the smallest scale a spatial
    // holds, so that its meshes collapse to a point until an animation scales them up.
    const bool hidden = d.singular || (parent[n] >= 0 && hidden_below[size_t(parent[n])]);
    hidden_below[size_t(n)] = hidden;
    if (hidden) {
      if (d.singular && !(parent[n] >= 0 && hidden_below[size_t(parent[n])]))
        report.warnings.push_back(where + ": its transform has a scale of zero, so it and its " +
                                  "children draw nothing until an animation scales them up");
      // Its mirroring is kept as for any node (animation may show it later): its own negative
      // axes split off in x, and the reflected local spatial under a mirrored parent.
      const bool parent_mirrored = out.parent >= 0 && scene.nodes[size_t(out.parent)].mirrored;
      const SignedSpatial local = spatial_from(out.rest);
      out.mirrored = parent_mirrored != local.mirrors;
      out.local = parent_mirrored ? reflected_x(local.spatial) : local.spatial;
      out.world =
          out.parent >= 0 ? combine(scene.nodes[size_t(out.parent)].world, out.local) : out.local;
      out.world.scale = std::max(out.world.scale, kSmallestScale);
    } else {
      out.world = d.spatial;
      out.mirrored = d.mirrored;
      out.local =
          out.parent >= 0 ? combine(inverse(scene.nodes[out.parent].world), out.world) : out.world;
    }
    report.mirrored_nodes += out.mirrored;
    if (!hidden && (d.scale_deviation > 1e-4f || d.shear > 1e-4f)) {
      if (options.unrepresentable == UnrepresentableTransform::refuse) {
        throw Error(where +
                    ": its transform has non-uniform scale or shear that a spatial cannot hold "
                    "(axis scales differ by " +
                    std::to_string(d.scale_deviation * 100.0f) + "%, shear cosine " +
                    std::to_string(d.shear) +
                    "); import with approximation to use the nearest spatial");
      }
      report.transforms.push_back(TransformIssue{out.name, d.scale_deviation, d.shear, true});
    }
    const int index = int(scene.nodes.size());
    scene_node[n] = index;
    if (node.mesh >= 0) {
      if (size_t(node.mesh) >= model.meshes.size())
        throw Error(where + " refers to mesh " + std::to_string(node.mesh) +
                    ", which does not exist");
      // Morph weights: the node's own, else the mesh's (zeros where neither has them).
      const tinygltf::Mesh& gltf_mesh = model.meshes[size_t(node.mesh)];
      if (!gltf_mesh.primitives.empty() && !gltf_mesh.primitives[0].targets.empty()) {
        const size_t targets = gltf_mesh.primitives[0].targets.size();
        const std::vector<double>& given = node.weights.empty() ? gltf_mesh.weights : node.weights;
        if (!given.empty() && given.size() != targets)
          throw Error(where + " has " + std::to_string(given.size()) + " morph weights for " +
                      std::to_string(targets) + " morph targets");
        out.rest_weights.assign(targets, 0.0f);
        for (size_t k = 0; k < given.size(); ++k) out.rest_weights[k] = float(given[k]);
        out.weights = out.rest_weights;
      }
      const bool skin_valid = node.skin >= 0 && size_t(node.skin) < model.skins.size();
      if (node.skin >= 0 && !skin_valid)
        throw Error(where + " refers to skin " + std::to_string(node.skin) +
                    ", which does not exist");
      const std::vector<glm::dmat4> copies = instancing_copies(model, node, where);
      bool copies_reported = false;
      // Points and lines: at the node, or at each copy; a mirror reflects their positions.
      for (const PointsOrLines& drawn : mesh_points[size_t(node.mesh)]) {
        const auto placed = [&](bool mirrored) {
          PointsOrLines p = drawn;
          p.node = index;
          p.node_to_world = out.world;
          if (mirrored) {
            for (vec3& position : p.positions) position.x = -position.x;
          }
          return p;
        };
        if (copies.empty()) {
          scene.points_and_lines.push_back(placed(out.mirrored));
          continue;
        }
        PointsOrLines plain = placed(false), reflected = placed(true);
        const Spatial to_node = inverse(out.world);
        for (const glm::dmat4& copy : copies) {
          const Decomposed c = decompose(world[n] * copy);
          if (!c.singular)
            (c.mirrored ? reflected : plain).copies.push_back(combine(to_node, c.spatial));
        }
        for (PointsOrLines* p : {&plain, &reflected}) {
          if (!p->copies.empty()) scene.points_and_lines.push_back(std::move(*p));
        }
      }
      for (auto [mesh, material] : mesh_draws[node.mesh]) {
        if (skin_valid && scene.meshes[mesh].skinned()) {
          if (!copies.empty())
            report.warnings.push_back(where + ": a skinned mesh is drawn once; its " +
                                      std::to_string(copies.size()) +
                                      " EXT_mesh_gpu_instancing copies are left out");
          // glTF: a skinned mesh is placed by its joints alone; the node's transform is ignored.
          Instance skinned{out.name, mesh, material, Spatial{}, index};
          skinned.skin = node.skin;
          scene.instances.push_back(skinned);
          continue;
        }
        if (skin_valid) {
          report.warnings.push_back(where + ": has a skin but mesh primitive '" +
                                    scene.meshes[mesh].name +
                                    "' has no JOINTS_0/WEIGHTS_0; drawn unskinned");
        }
        const auto mirrored_copy_of = [&](uint32_t plain) {
          auto [it, inserted] = mirrored_mesh.try_emplace(plain, 0u);
          if (inserted) {
            scene.meshes.push_back(mirrored_x(scene.meshes[plain]));
            it->second = uint32_t(scene.meshes.size() - 1);
          }
          return it->second;
        };
        if (copies.empty()) {
          scene.instances.push_back(Instance{out.name, out.mirrored ? mirrored_copy_of(mesh) : mesh,
                                             material, out.world, index});
          continue;
        }
        // GPU instancing: each copy's world transform as a spatial, relative to the node's so that
        // copies follow the node's animation; mirrored copies draw the mirrored mesh, so they go
        // in an instance of their own.
        Instance plain{out.name, mesh, material, out.world, index};
        Instance mirrored{out.name + " (mirrored copies)", mirrored_copy_of(mesh), material,
                          out.world, index};
        const Spatial to_node = inverse(out.world);
        for (size_t k = 0; k < copies.size(); ++k) {
          const Decomposed c = decompose(world[n] * copies[k]);
          if (c.singular) continue;  // a copy scaled to nothing draws nothing
          if (c.scale_deviation > 1e-4f || c.shear > 1e-4f) {
            if (options.unrepresentable == UnrepresentableTransform::refuse)
              throw Error(where + ": GPU instance " + std::to_string(k) +
                          " has non-uniform scale or shear that a spatial cannot hold");
            if (!copies_reported)
              report.transforms.push_back(
                  TransformIssue{out.name + " (GPU instances)", c.scale_deviation, c.shear, true});
            copies_reported = true;
          }
          (c.mirrored ? mirrored : plain).copies.push_back(combine(to_node, c.spatial));
        }
        for (Instance* i : {&plain, &mirrored}) {
          if (!i->copies.empty()) scene.instances.push_back(std::move(*i));
        }
      }
    }
    if (node.camera >= 0) {
      if (size_t(node.camera) >= model.cameras.size())
        throw Error(where + " refers to camera " + std::to_string(node.camera) +
                    ", which does not exist");
      const tinygltf::Camera& c = model.cameras[node.camera];
      SceneCamera camera;
      camera.name = c.name.empty() ? "camera " + std::to_string(node.camera) : c.name;
      camera.node = index;
      camera.camera.camera_to_world = Spatial{out.world.rotation, out.world.position, 1.0f};
      if (c.type == "perspective") {
        camera.camera.fov_y = glm::clamp(float(c.perspective.yfov), 0.01f, 3.1f);
        camera.camera.near_plane = std::max(float(c.perspective.znear), 1e-4f);
        camera.aspect_ratio = float(c.perspective.aspectRatio);
      } else {
        // glTF: ymag is half the view's height; the width follows from the image's aspect,
        // as a perspective camera's does (xmag / ymag is kept as the camera's aspect ratio).
        camera.camera.orthographic = true;
        camera.camera.half_height = std::abs(float(c.orthographic.ymag));
        camera.camera.near_plane = std::max(float(c.orthographic.znear), 0.0f);
        camera.camera.far_plane = float(c.orthographic.zfar);
        if (c.orthographic.ymag != 0.0)
          camera.aspect_ratio = std::abs(float(c.orthographic.xmag / c.orthographic.ymag));
        if (!(camera.camera.far_plane > camera.camera.near_plane) ||
            !(camera.camera.half_height > 0.0f))
          throw Error(where + ": orthographic camera '" + camera.name +
                      "' needs ymag != 0 and zfar > znear");
      }
      out.camera = int32_t(scene.cameras.size());
      scene.cameras.push_back(camera);
    }
    if (const auto ext = node.extensions.find("KHR_lights_punctual");
        ext != node.extensions.end() && ext->second.Has("light")) {
      const tinygltf::Value& light_value = ext->second.Get("light");
      if (!light_value.IsInt())
        throw Error(where + ": KHR_lights_punctual.light must be an integer");
      const int light = light_value.GetNumberAsInt();
      if (light < 0 || size_t(light) >= model.lights.size())
        throw Error(where + " refers to light " + std::to_string(light) + ", which does not exist");
      const tinygltf::Light& l = model.lights[light];
      PunctualLight out_light;
      out_light.name = l.name.empty() ? "light " + std::to_string(light) : l.name;
      out_light.type = l.type == "directional" ? LightType::directional
                       : l.type == "spot"      ? LightType::spot
                                               : LightType::point;
      if (l.type != "directional" && l.type != "spot" && l.type != "point") {
        throw Error(where + ": light type '" + l.type + "' is not one of directional, point, spot");
      }
      if (l.color.size() == 3)
        out_light.color = vec3(float(l.color[0]), float(l.color[1]), float(l.color[2]));
      out_light.intensity = float(l.intensity);
      out_light.range = float(l.range);
      out_light.inner_cone = float(l.spot.innerConeAngle);
      out_light.outer_cone = float(l.spot.outerConeAngle);
      out_light.node = index;
      out_light.position = out.world.position;
      out_light.direction = out.world.apply_direction(vec3(0, 0, -1));
      out.light = int32_t(scene.lights.size());
      scene.lights.push_back(out_light);
    }
    scene.nodes.push_back(out);
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
  }
  scene.skins = import_skins(model, scene_node, options, report, where_file);
  scene.animations = gltf::import_animations(model, scene_node, where_file, report.warnings);
  if (scene.instances.empty() && scene.points_and_lines.empty())
    report.warnings.push_back(where_file + ": the scene draws no meshes");
  try {
    validate(scene);
  } catch (const Error& e) {
    throw Error(where_file + ": " + e.what());  // e.g. a vertex naming a joint its skin lacks
  }
  if (report_out) *report_out = std::move(report);
  return scene;
}

}  // namespace versor
