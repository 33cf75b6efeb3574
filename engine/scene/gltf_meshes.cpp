#include "gltf_meshes.h"

#include "gltf_accessors.h"
#include "gltf_materials.h"
#include "versor/error.h"

namespace versor::gltf {

namespace {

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
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    const std::string joints = vertex_stream_name(joints_stream(set));
    const std::string weights = vertex_stream_name(weights_stream(set));
    if (int a = attribute(p, joints.c_str()); a >= 0)
      s.influences[set].joints = gltf::read_joints(model, a, where + " " + joints);
    if (int a = attribute(p, weights.c_str()); a >= 0)
      s.influences[set].weights = gltf::read_weights(model, a, where + " " + weights);
    if (s.influences[set].joints.empty() != s.influences[set].weights.empty())
      throw Error(where + ": " + joints + " and " + weights + " must come together");
  }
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

// A triangle primitive as a scene mesh: its streams read, its frames built and the hemisphere
// preprocessing (Algorithm 2.2) applied; its report is appended to report.primitives.
Mesh import_triangles(const tinygltf::Model& model, const tinygltf::Mesh& m,
                      const tinygltf::Primitive& p, const std::string& where,
                      const std::string& where_file, const Scene& scene,
                      const ImportOptions& options, ImportReport& report) {
  for (size_t k = 0; k < p.targets.size(); ++k) {
    for (const auto& [name, accessor] : p.targets[k]) {
      if (name != "POSITION" && name != "NORMAL" && name != "TANGENT")
        report.warnings.push_back(where + ": morph target " + std::to_string(k) + "'s " + name +
                                  " is not morphed (Versor morphs POSITION, NORMAL, TANGENT)");
    }
  }
  if (!p.targets.empty() && p.targets.size() != m.primitives[0].targets.size())
    throw Error(where + " has " + std::to_string(p.targets.size()) +
                " morph targets, primitive 0 " + std::to_string(m.primitives[0].targets.size()) +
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
                    " texture samples " + attribute_name + ", which the primitive does not have");
    }
  }
  VertexStreams streams = read_streams(model, p, where, uv_set);
  if (!p.targets.empty()) {
    if (!m.weights.empty() && m.weights.size() != p.targets.size())
      throw Error(where + ": the mesh has " + std::to_string(m.weights.size()) + " weights for " +
                  std::to_string(p.targets.size()) + " morph targets");
    streams.target_weights.assign(p.targets.size(), 0.0f);
    for (size_t k = 0; k < m.weights.size(); ++k) streams.target_weights[k] = float(m.weights[k]);
  }
  primitive.vertices_in = streams.positions.size();
  primitive.faces_in = streams.indices.size() / 3;
  Mesh mesh;
  try {
    mesh = build_mesh(streams, &primitive.tangent_frames);
    if (options.hemisphere)
      primitive.hemisphere = make_hemisphere_consistent(mesh, {options.choose_signs});
  } catch (const Error& e) {
    // Geometry errors (a zero-area triangle's normal, say) name the file and primitive too.
    const std::string message = e.what();
    if (message.rfind(where_file, 0) == 0) throw;
    throw Error(where + ": " + message);
  }
  report.primitives.push_back(std::move(primitive));
  return mesh;
}

// KHR_materials_variants: the primitive's material under each of the file's `variant_count`
// variants, `material` where its mappings name none (empty when the file has no variants).
std::vector<uint32_t> variant_materials(const tinygltf::Primitive& p, uint32_t material,
                                        size_t variant_count, const tinygltf::Model& model,
                                        const std::string& where) {
  if (variant_count == 0) return {};
  std::vector<uint32_t> out(variant_count, material);
  const auto ext = p.extensions.find("KHR_materials_variants");
  if (ext == p.extensions.end() || !ext->second.IsObject() || !ext->second.Has("mappings"))
    return out;
  const tinygltf::Value& mappings = ext->second.Get("mappings");
  for (size_t i = 0; mappings.IsArray() && i < mappings.ArrayLen(); ++i) {
    const tinygltf::Value& mapping = mappings.Get(int(i));
    const int m = mapping.Has("material") && mapping.Get("material").IsInt()
                      ? mapping.Get("material").GetNumberAsInt()
                      : -1;
    if (m < 0 || size_t(m) >= model.materials.size())
      throw Error(where + ": KHR_materials_variants mapping " + std::to_string(i) +
                  " names material " + std::to_string(m) + ", which does not exist");
    const tinygltf::Value& variants = mapping.Get("variants");
    for (size_t k = 0; variants.IsArray() && k < variants.ArrayLen(); ++k) {
      const int v = variants.Get(int(k)).IsInt() ? variants.Get(int(k)).GetNumberAsInt() : -1;
      if (v < 0 || size_t(v) >= variant_count)
        throw Error(where + ": KHR_materials_variants mapping " + std::to_string(i) +
                    " names variant " + std::to_string(v) + "; the file has " +
                    std::to_string(variant_count));
      out[size_t(v)] = uint32_t(m);
    }
  }
  return out;
}

}  // namespace

ImportedMeshes import_meshes(const tinygltf::Model& model, const ImportOptions& options,
                             const std::string& where_file, Scene& scene, ImportReport& report) {
  const size_t variant_count = scene.variants.size();
  size_t total_primitives = 0, done_primitives = 0;
  for (const tinygltf::Mesh& m : model.meshes) total_primitives += m.primitives.size();
  ImportedMeshes out;
  out.draws.resize(model.meshes.size());
  out.points_and_lines.resize(model.meshes.size());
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
        drawn.material = p.material >= 0 ? uint32_t(p.material) : default_material(scene);
        if (!drawn.indices.empty()) out.points_and_lines[mi].push_back(std::move(drawn));
        if (options.progress) options.progress(++done_primitives, total_primitives);
        continue;
      }
      if (mode > TINYGLTF_MODE_TRIANGLE_FAN) {
        report.warnings.push_back(where + ": mode " + std::to_string(mode) +
                                  " is not a glTF primitive mode; the primitive is left out");
        if (options.progress) options.progress(++done_primitives, total_primitives);
        continue;
      }
      scene.meshes.push_back(
          import_triangles(model, m, p, where, where_file, scene, options, report));
      const uint32_t material = p.material >= 0 ? uint32_t(p.material) : default_material(scene);
      out.draws[mi].push_back({uint32_t(scene.meshes.size() - 1), material,
                               variant_materials(p, material, variant_count, model, where)});
      if (options.progress) options.progress(++done_primitives, total_primitives);
    }
  }
  return out;
}

}  // namespace versor::gltf
