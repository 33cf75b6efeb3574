#include "versor/scene/vsr_format.h"

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <type_traits>

#include "versor/error.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/math/octahedral.h"

namespace versor {

namespace {

constexpr char kMagic[8] = {'V', 'E', 'R', 'S', 'O', 'R', '\r', '\n'};
constexpr size_t kHeaderSize = 32;
// Each mesh's vertex format tag.
constexpr uint32_t kFloatMesh = 0;
constexpr uint32_t kCompactMesh = 1;
// Each mesh's reference frame encoding tag.
constexpr uint32_t kFloatReference = 0;
constexpr uint32_t kOctahedralReference = 1;

uint64_t fnv1a(std::span<const uint8_t> bytes) {
  uint64_t h = 14695981039346656037ull;
  for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  return h;
}

// ---- archives ----
// Each record's fields are described once, by a function template `*_fields(ar, record)` that
// calls ar.field(value, what) for each field in file order; the Writer appends the fields, the
// Reader reads them back (`what` names the field in the reader's messages). Lists are a 64-bit
// count followed by the items; enumerations are uint32_t values, bools uint32_t 0 or 1.

class Writer {
 public:
  static constexpr bool kReading = false;
  explicit Writer(VertexFormat vertex_format) : format(vertex_format) {}

  const VertexFormat format;  // of every mesh
  std::vector<uint8_t> bytes;

  template <class T>
  void field(const T& value, const char* = nullptr) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_enum_v<T>);
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void field(const bool& flag, const char* = nullptr) { field(uint32_t(flag ? 1 : 0)); }
  void field(const std::string& s, const char* = nullptr) {
    field(uint64_t(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  template <class T>
  void field(const std::vector<T>& values, const char* = nullptr) {
    static_assert(std::is_trivially_copyable_v<T>);
    field(uint64_t(values.size()));
    const auto* p = reinterpret_cast<const uint8_t*>(values.data());
    bytes.insert(bytes.end(), p, p + values.size() * sizeof(T));
  }
  void field(const quat& q, const char* = nullptr) { field(to_vec4(q)); }
  void field(const Spatial& s, const char* = nullptr) {
    field(s.rotation);
    field(vec4(s.position, s.scale));
  }
  // A vec3 and a float as one vec4 (a colour and its opacity).
  void field_xyz_w(const vec3& xyz, const float& w, const char* = nullptr) { field(vec4(xyz, w)); }
  // An enumeration up to `last`; returns whether the value is one (always, when writing).
  template <class E>
  bool enumeration(const E& value, E /*last*/, const char* = nullptr) {
    field(uint32_t(value));
    return true;
  }
  // The count, then fields(item, index) for each item.
  template <class T, class Fields>
  void list(const std::vector<T>& items, size_t /*item_bytes*/, const char*, Fields&& fields) {
    field(uint64_t(items.size()));
    for (size_t i = 0; i < items.size(); ++i) fields(items[i], i);
  }
  // The reader's checks of what it has read; what is written has nothing to refuse.
  template <class Message>
  void refuse_unless(bool, Message&&) const {}
};

class Reader {
 public:
  static constexpr bool kReading = true;
  Reader(std::span<const uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  template <class T>
  T pod(const char* what) {
    T value;
    need(sizeof(T), what);
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  template <class T>
  std::vector<T> array(const char* what) {
    const uint64_t n = count(sizeof(T), what);
    std::vector<T> values(n);
    if (n) std::memcpy(values.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }

  template <class T>
  void field(T& value, const char* what) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_enum_v<T>);
    value = pod<T>(what);
  }
  void field(bool& flag, const char* what) { flag = pod<uint32_t>(what) != 0; }
  void field(std::string& s, const char* what) {
    const uint64_t n = count(1, what);
    s.assign(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
  }
  template <class T>
  void field(std::vector<T>& values, const char* what) {
    values = array<T>(what);
  }
  void field(quat& q, const char* what) { q = from_vec4(pod<vec4>(what)); }
  void field(Spatial& s, const char* what) {
    const vec4 r = pod<vec4>(what), p = pod<vec4>(what);
    s = Spatial{from_vec4(r), vec3(p), p.w};
  }
  void field_xyz_w(vec3& xyz, float& w, const char* what) {
    const vec4 v = pod<vec4>(what);
    xyz = vec3(v);
    w = v.w;
  }
  template <class E>
  bool enumeration(E& value, E last, const char* what) {
    const uint32_t v = pod<uint32_t>(what);
    if (v > uint32_t(last)) return false;
    value = E(v);
    return true;
  }
  // At least `item_bytes` per item must be left for the count to be believed.
  template <class T, class Fields>
  void list(std::vector<T>& items, size_t item_bytes, const char* what, Fields&& fields) {
    for (uint64_t n = count(item_bytes, what); n > 0; --n) {
      T item;
      fields(item, items.size());
      items.push_back(std::move(item));
    }
  }
  // Throws versor::Error naming the file and message() unless `ok`.
  template <class Message>
  void refuse_unless(bool ok, Message&& message) const {
    if (!ok) throw Error(name_ + ": " + message());
  }

  // A count of elements of `size` bytes that must fit in what is left.
  uint64_t count(size_t size, const char* what) {
    const uint64_t n = pod<uint64_t>(what);
    if (size > 0 && n > (bytes_.size() - at_) / size) {
      throw Error(name_ + ": " + what + " claims " + std::to_string(n) +
                  " elements, more than the file holds");
    }
    return n;
  }
  bool done() const { return at_ == bytes_.size(); }

 private:
  void need(size_t n, const char* what) {
    if (bytes_.size() - at_ < n) {
      throw Error(name_ + ": truncated at byte " + std::to_string(kHeaderSize + at_) +
                  " while reading " + what);
    }
  }
  std::span<const uint8_t> bytes_;
  size_t at_ = 0;
  const std::string& name_;
};

// ---- meshes ----

template <class Archive, class Influences>
void influence_fields(Archive& ar, Influences& set) {
  ar.field(set.wide_joints, "mesh influence joint width");
  ar.field(set.joints, "mesh joints");
  ar.field(set.joints_wide, "mesh wide joints");
  ar.field(set.weights, "mesh weights");
}

// A float mesh's streams after its positions and frames: the UV sets, colours and skin
// influences, in VertexStream order.
template <class Archive, class M>
void float_stream_fields(Archive& ar, M& m) {
  for_each_vertex_stream(
      [&](VertexStream stream, auto& values) {
        if (stream < VertexStream::uv0 || stream >= VertexStream::reference_normal) return;
        const std::string what = "mesh " + vertex_stream_name(stream);
        ar.field(values, what.c_str());
      },
      m);
}

template <class Archive, class M>
void morph_fields(Archive& ar, M& m) {
  ar.list(m.targets, 24, "morph targets", [&](auto& target, size_t) {
    ar.field(target.positions, "morph target positions");
    ar.field(target.normals, "morph target normals");
    ar.field(target.tangents, "morph target tangents");
  });
  ar.field(m.target_weights, "morph target weights");
}

// Whether a compact file can hold `m`'s reference NORMAL/TANGENT as octahedral directions: unit
// vectors (the direction is all that is kept) whose tangent handedness is the frame's (kept once).
bool octahedral_reference(const Mesh& m) {
  const auto unit = [](const vec3& v) { return std::abs(glm::length(v) - 1.0f) < 1e-3f; };
  for (size_t v = 0; v < m.reference_normals.size(); ++v)
    if (!unit(m.reference_normals[v])) return false;
  for (size_t v = 0; v < m.reference_tangents.size(); ++v) {
    const vec4& t = m.reference_tangents[v];
    if (!unit(vec3(t)) || t.w != m.tangent_frames[v].handedness) return false;
  }
  return true;
}

// The reference pipeline's streams: float in a float file; octahedral (4 bytes each instead of 12
// and 16) in a compact one where octahedral_reference allows.
void write_reference_frames(Writer& w, const Mesh& m) {
  const bool octahedral = w.format == VertexFormat::compact && octahedral_reference(m);
  w.field(octahedral ? kOctahedralReference : kFloatReference);
  if (!octahedral) {
    w.field(m.reference_normals);
    w.field(m.reference_tangents);
    return;
  }
  std::vector<uint32_t> normals, tangents;
  for (const vec3& n : m.reference_normals) normals.push_back(encode_octahedral(n));
  for (const vec4& t : m.reference_tangents) tangents.push_back(encode_octahedral(vec3(t)));
  w.field(normals);
  w.field(tangents);
}

// 16-bit where the vertex count allows.
void write_indices(Writer& w, const Mesh& m) {
  if (m.vertex_count() <= size_t(std::numeric_limits<uint16_t>::max()) + 1) {
    w.field(uint32_t(2));
    w.field(std::vector<uint16_t>(m.indices.begin(), m.indices.end()));
  } else {
    w.field(uint32_t(4));
    w.field(m.indices);
  }
}

void mesh_fields(Writer& w, const Mesh& m) {
  w.field(m.name);
  w.field(w.format == VertexFormat::compact ? kCompactMesh : kFloatMesh);
  if (w.format == VertexFormat::compact) {
    const CompactVertices compact = compact_vertices(m);
    w.field(compact.ranges);
    w.field(compact.vertices);
    for (size_t s = 1, stream = 0; s < kUvSetCount; ++s)
      w.field(m.uv_sets[s].empty() ? std::vector<uint32_t>{} : compact.extra_uvs[stream++]);
    w.field(m.colors);
    for (const CompactInfluences& set : compact.influences) influence_fields(w, set);
  } else {
    std::vector<vec4> positions(m.vertex_count()), frames(m.vertex_count());
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      positions[v] = vec4(m.positions[v], m.tangent_frames[v].handedness);
      frames[v] = to_vec4(m.tangent_frames[v].rotation);
    }
    w.field(positions);
    w.field(frames);
    float_stream_fields(w, m);
  }
  write_reference_frames(w, m);
  write_indices(w, m);
  morph_fields(w, m);
}

CompactInfluences read_influences(Reader& r, const std::string& mesh, size_t vertices) {
  CompactInfluences set;
  influence_fields(r, set);
  const size_t n = set.weights.empty() ? 0 : 4 * vertices;
  const size_t joints = set.wide_joints ? set.joints_wide.size() : set.joints.size();
  const size_t other = set.wide_joints ? set.joints.size() : set.joints_wide.size();
  r.refuse_unless(set.weights.size() == n && joints == n && other == 0,
                  [&] { return "mesh '" + mesh + "': skin influences do not match the vertices"; });
  return set;
}

// A compact mesh's vertices, decoded into `m` as the GPU decodes them.
void read_compact_vertices(Reader& r, Mesh& m) {
  CompactVertices compact;
  compact.ranges = r.pod<shader::GpuCompactRanges>("mesh compact ranges");
  compact.vertices = r.array<CompactVertex>("mesh compact vertices");
  const size_t n = compact.vertices.size();
  std::array<bool, kUvSetCount> has_set{true};
  for (size_t s = 1; s < kUvSetCount; ++s) {
    std::vector<uint32_t> stream = r.array<uint32_t>("mesh compact uvs");
    if (stream.empty()) continue;
    r.refuse_unless(stream.size() == n, [&] {
      return "mesh '" + m.name + "': " + uv_set_name(s) + " does not match the vertices";
    });
    has_set[s] = true;
    compact.extra_uvs.push_back(std::move(stream));
  }
  m.colors = r.array<vec4>("mesh colours");
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    compact.influences[set] = read_influences(r, m.name, n);
    r.refuse_unless(
        set == 0 || !compact.influences[set - 1].weights.empty() ||
            compact.influences[set].weights.empty(),
        [&] { return "mesh '" + m.name + "': a second set of skin influences without a first"; });
  }
  m.positions.resize(n);
  m.tangent_frames.resize(n);
  for (size_t s = 0; s < kUvSetCount; ++s)
    if (has_set[s]) m.uv_sets[s].resize(n);
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    if (compact.influences[set].weights.empty()) continue;
    m.influences[set].joints.resize(n);
    m.influences[set].weights.resize(n);
  }
  m = decode_compact_vertices(m, compact);
}

void read_float_vertices(Reader& r, Mesh& m) {
  const auto positions = r.array<vec4>("mesh positions");
  const auto frames = r.array<vec4>("mesh frames");
  r.refuse_unless(frames.size() == positions.size(),
                  [&] { return "mesh '" + m.name + "': frame and position counts differ"; });
  for (size_t v = 0; v < positions.size(); ++v) {
    m.positions.push_back(vec3(positions[v]));
    m.tangent_frames.push_back(TangentFrame{from_vec4(frames[v]), positions[v].w});
  }
  float_stream_fields(r, m);
}

void read_reference_frames(Reader& r, Mesh& m) {
  const uint32_t encoding = r.pod<uint32_t>("mesh reference frame encoding");
  if (encoding == kFloatReference) {
    m.reference_normals = r.array<vec3>("mesh reference normals");
    m.reference_tangents = r.array<vec4>("mesh reference tangents");
    return;
  }
  r.refuse_unless(encoding == kOctahedralReference, [&] {
    return "mesh '" + m.name + "': unknown reference frame encoding " + std::to_string(encoding);
  });
  const auto normals = r.array<uint32_t>("mesh reference normals");
  const auto tangents = r.array<uint32_t>("mesh reference tangents");
  const size_t n = m.vertex_count();
  r.refuse_unless(
      (normals.empty() || normals.size() == n) && (tangents.empty() || tangents.size() == n),
      [&] { return "mesh '" + m.name + "': reference frames do not match the vertices"; });
  for (const uint32_t code : normals) m.reference_normals.push_back(decode_octahedral(code));
  for (size_t v = 0; v < tangents.size(); ++v)
    m.reference_tangents.push_back(
        vec4(decode_octahedral(tangents[v]), m.tangent_frames[v].handedness));
}

void read_indices(Reader& r, Mesh& m) {
  const uint32_t width = r.pod<uint32_t>("mesh index width");
  if (width == 2) {
    const auto narrow = r.array<uint16_t>("mesh indices");
    m.indices.assign(narrow.begin(), narrow.end());
  } else {
    r.refuse_unless(width == 4, [&] {
      return "mesh '" + m.name + "': index width " + std::to_string(width) + " (2 or 4 bytes)";
    });
    m.indices = r.array<uint32_t>("mesh indices");
  }
}

void mesh_fields(Reader& r, Mesh& m) {
  r.field(m.name, "mesh name");
  const uint32_t format = r.pod<uint32_t>("mesh vertex format");
  r.refuse_unless(format == kCompactMesh || format == kFloatMesh, [&] {
    return "mesh '" + m.name + "': unknown vertex format " + std::to_string(format);
  });
  if (format == kCompactMesh)
    read_compact_vertices(r, m);
  else
    read_float_vertices(r, m);
  read_reference_frames(r, m);
  read_indices(r, m);
  morph_fields(r, m);
}

// ---- the other records ----

template <class Archive, class Ref>
void texture_ref_fields(Archive& ar, Ref& t) {
  ar.field(t.texture, "material texture");
  ar.field(t.uv_set, "material texture");
  ar.field(t.transform.offset, "texture transform");
  ar.field(t.transform.rotation, "texture transform");
  ar.field(t.transform.scale, "texture transform");
}

template <class Archive, class M>
void material_fields(Archive& ar, M& m) {
  ar.field(m.name, "material name");
  ar.field_xyz_w(m.base_color, m.opacity, "material colour");
  texture_ref_fields(ar, m.base_color_texture);
  texture_ref_fields(ar, m.normal_texture);
  ar.field(m.normal_scale, "material");
  ar.field(m.metallic, "material");
  ar.field(m.roughness, "material");
  texture_ref_fields(ar, m.metallic_roughness_texture);
  texture_ref_fields(ar, m.occlusion_texture);
  ar.field(m.occlusion_strength, "material");
  ar.field(m.emissive, "material emissive");
  texture_ref_fields(ar, m.emissive_texture);
  ar.refuse_unless(ar.enumeration(m.alpha_mode, AlphaMode::blend, "material"),
                   [&] { return "material '" + m.name + "' has an unknown alpha mode"; });
  ar.field(m.alpha_cutoff, "material");
  ar.field(m.anisotropy_strength, "material");
  ar.field(m.anisotropy_rotation, "material");
  texture_ref_fields(ar, m.anisotropy_texture);
  ar.field(m.specular, "material");
  ar.field(m.shininess, "material");
  ar.field(m.normal_strength, "material");
  ar.refuse_unless(ar.enumeration(m.pattern, NormalPattern::bumps, "material"),
                   [&] { return "material '" + m.name + "' has an unknown pattern"; });
  ar.field(m.pattern_cells, "material");
  ar.field(m.checker_contrast, "material");
  ar.field(m.double_sided, "material");
  ar.field(m.unlit, "material");
  ar.field(m.dielectric.ior, "material ior");
  ar.field(m.dielectric.factor, "material specular");
  texture_ref_fields(ar, m.dielectric.texture);
  ar.field(m.dielectric.color, "material specular colour");
  texture_ref_fields(ar, m.dielectric.color_texture);
  ar.field(m.clearcoat.factor, "material clearcoat");
  texture_ref_fields(ar, m.clearcoat.texture);
  ar.field(m.clearcoat.roughness, "material clearcoat");
  texture_ref_fields(ar, m.clearcoat.roughness_texture);
  texture_ref_fields(ar, m.clearcoat.normal_texture);
  ar.field(m.clearcoat.normal_scale, "material clearcoat");
  ar.field(m.sheen.color, "material sheen");
  texture_ref_fields(ar, m.sheen.color_texture);
  ar.field(m.sheen.roughness, "material sheen");
  texture_ref_fields(ar, m.sheen.roughness_texture);
  ar.field(m.transmission.factor, "material transmission");
  texture_ref_fields(ar, m.transmission.texture);
  ar.field(m.volume.thickness, "material volume");
  texture_ref_fields(ar, m.volume.thickness_texture);
  ar.field(m.volume.attenuation_distance, "material volume");
  ar.field(m.volume.attenuation_color, "material volume");
  ar.field(m.volume.dispersion, "material dispersion");
  ar.field(m.iridescence.factor, "material iridescence");
  texture_ref_fields(ar, m.iridescence.texture);
  ar.field(m.iridescence.ior, "material iridescence");
  ar.field(m.iridescence.thickness_min, "material iridescence");
  ar.field(m.iridescence.thickness_max, "material iridescence");
  texture_ref_fields(ar, m.iridescence.thickness_texture);
}

template <class Archive, class S>
void sampler_fields(Archive& ar, S& s) {
  // Every mode is read before any is refused.
  bool known = ar.enumeration(s.mag, Filter::linear, "sampler");
  known = ar.enumeration(s.min, Filter::linear, "sampler") && known;
  ar.field(s.mipmaps, "sampler");
  known = ar.enumeration(s.mip, Filter::linear, "sampler") && known;
  known = ar.enumeration(s.wrap_u, Wrap::mirrored_repeat, "sampler") && known;
  known = ar.enumeration(s.wrap_v, Wrap::mirrored_repeat, "sampler") && known;
  ar.refuse_unless(known, [] { return std::string("a sampler has unknown modes"); });
}

// `index`: the node's own, which its parent's must come before.
template <class Archive, class N>
void node_fields(Archive& ar, N& node, size_t index) {
  ar.field(node.name, "node name");
  ar.field(node.parent, "node");
  ar.field(node.local, "node");
  ar.field(node.world, "node");
  ar.field(node.mirrored, "node");
  ar.field(node.camera, "node");
  ar.field(node.light, "node");
  ar.field(node.rest.translation, "node");
  ar.field(node.rest.rotation, "node");
  ar.field(node.rest.scale, "node");
  ar.field(node.rest_weights, "node morph weights");
  if constexpr (Archive::kReading) {
    node.weights = node.rest_weights;  // a node read is at rest
    node.pose = node.rest;
    ar.refuse_unless(node.parent >= -1 && node.parent < int32_t(index),
                     [&] { return "node '" + node.name + "' has a bad parent"; });
  }
}

template <class Archive, class I>
void instance_fields(Archive& ar, I& i) {
  ar.field(i.name, "instance name");
  ar.field(i.mesh, "instance");
  ar.field(i.material, "instance");
  ar.field(i.node_to_world, "instance");
  ar.field(i.node, "instance");
  ar.field(i.skin, "instance");
  ar.field(i.variant_materials, "instance material variants");
  ar.field(i.default_material, "instance");
  ar.list(i.copies, 32, "instance copies",
          [&](auto& copy, size_t) { ar.field(copy, "instance copy"); });
}

template <class Archive, class P>
void points_or_lines_fields(Archive& ar, P& p) {
  ar.field(p.name, "points or lines name");
  ar.refuse_unless(ar.enumeration(p.kind, PrimitiveKind::lines, "points or lines"),
                   [&] { return "'" + p.name + "' is neither points nor lines"; });
  ar.field(p.positions, "points or lines positions");
  ar.field(p.colors, "points or lines colours");
  ar.field(p.indices, "points or lines indices");
  ar.field(p.material, "points or lines");
  ar.field(p.node, "points or lines");
  ar.field(p.node_to_world, "points or lines");
  ar.list(p.copies, 32, "points or lines copies",
          [&](auto& copy, size_t) { ar.field(copy, "points or lines copy"); });
}

template <class Archive, class C>
void camera_fields(Archive& ar, C& c) {
  ar.field(c.camera_to_world, "camera");
  ar.field(c.fov_y, "camera fov");
  ar.field(c.near_plane, "camera near plane");
  ar.field(c.orthographic, "camera projection");
  ar.field(c.half_height, "camera height");
  ar.field(c.far_plane, "camera far plane");
}

template <class Archive, class L>
void light_fields(Archive& ar, L& l) {
  ar.field(l.name, "light name");
  ar.refuse_unless(ar.enumeration(l.type, LightType::spot, "light"),
                   [&] { return "light '" + l.name + "' has an unknown type"; });
  ar.field(l.color, "light");
  ar.field(l.intensity, "light");
  ar.field(l.range, "light");
  ar.field(l.inner_cone, "light");
  ar.field(l.outer_cone, "light");
  ar.field(l.node, "light");
  ar.field(l.position, "light");
  ar.field(l.direction, "light");
}

template <class Archive, class A>
void animation_fields(Archive& ar, A& a) {
  ar.field(a.name, "animation name");
  ar.field(a.start, "animation");
  ar.field(a.end, "animation");
  ar.list(a.channels, 8, "animation channels", [&](auto& channel, size_t) {
    ar.field(channel.node, "animation channel");
    bool known = ar.enumeration(channel.path, AnimationPath::weights, "animation channel");
    known =
        ar.enumeration(channel.interpolation, Interpolation::cubic_spline, "animation channel") &&
        known;
    ar.refuse_unless(known,
                     [&] { return "animation '" + a.name + "' has a channel of unknown kind"; });
    ar.field(channel.times, "animation key times");
    ar.field(channel.values, "animation key values");
    ar.field(channel.weights, "animation key weights");
    ar.field(channel.weight_count, "animation channel");
  });
}

// The payload: the whole scene, record by record.
template <class Archive, class S>
void scene_fields(Archive& ar, S& scene) {
  ar.field(scene.name, "scene name");
  ar.list(scene.meshes, 8, "meshes", [&](auto& mesh, size_t) { mesh_fields(ar, mesh); });
  // Levels of detail: per mesh, its coarser levels (a scene may list them for fewer meshes).
  if constexpr (Archive::kReading) scene.levels_of_detail.resize(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    std::remove_reference_t<decltype(scene.levels_of_detail[m])> none;
    auto& levels = m < scene.levels_of_detail.size() ? scene.levels_of_detail[m] : none;
    ar.list(levels, 8, "levels of detail", [&](auto& level, size_t) {
      ar.field(level.mesh, "level of detail mesh");
      ar.field(level.error, "level of detail error");
    });
  }
  ar.list(scene.materials, 8, "materials", [&](auto& m, size_t) { material_fields(ar, m); });
  ar.list(scene.textures, 8, "textures", [&](auto& t, size_t) {
    ar.field(t.image, "texture");
    ar.field(t.sampler, "texture");
  });
  ar.list(scene.samplers, 24, "samplers", [&](auto& s, size_t) { sampler_fields(ar, s); });
  ar.list(scene.images, 16, "images", [&](auto& image, size_t) {
    ar.field(image.name, "image name");
    ar.field(image.encoded, "image data");
  });
  ar.list(scene.nodes, 8, "nodes", [&](auto& node, size_t n) { node_fields(ar, node, n); });
  ar.list(scene.instances, 8, "instances", [&](auto& i, size_t) { instance_fields(ar, i); });
  ar.list(scene.points_and_lines, 8, "points and lines",
          [&](auto& p, size_t) { points_or_lines_fields(ar, p); });
  ar.list(scene.cameras, 8, "cameras", [&](auto& c, size_t) {
    ar.field(c.name, "camera name");
    ar.field(c.node, "camera");
    camera_fields(ar, c.camera);
    ar.field(c.aspect_ratio, "camera");
  });
  ar.list(scene.lights, 8, "lights", [&](auto& l, size_t) { light_fields(ar, l); });
  ar.list(scene.skins, 8, "skins", [&](auto& skin, size_t) {
    ar.field(skin.name, "skin name");
    ar.field(skin.joints, "skin joints");
    ar.list(skin.inverse_bind, 32, "inverse bind spatials",
            [&](auto& s, size_t) { ar.field(s, "skin"); });
  });
  ar.list(scene.animations, 8, "animations", [&](auto& a, size_t) { animation_fields(ar, a); });
  ar.list(scene.variants, 8, "material variants", [&](auto& v, size_t) { ar.field(v, "variant name"); });
  camera_fields(ar, scene.camera);
  ar.field(scene.light.direction_to_light, "default light");
  ar.field(scene.light.color, "default light");
  ar.field(scene.ambient, "ambient");
  ar.refuse_unless(ar.enumeration(scene.shading, ShadingModel::pbr, "shading model"),
                   [] { return std::string("unknown shading model"); });
}

}  // namespace

std::vector<uint8_t> encode_vsr(const Scene& scene, VertexFormat format) {
  Writer w(format);
  w.bytes.resize(kHeaderSize);  // filled in at the end, once the payload's size and hash are known
  scene_fields(w, scene);

  std::vector<uint8_t> file = std::move(w.bytes);
  const std::span<const uint8_t> payload = std::span<const uint8_t>(file).subspan(kHeaderSize);
  const uint32_t version = kVsrVersion, reserved = 0;
  const uint64_t size = payload.size(), hash = fnv1a(payload);
  std::memcpy(file.data(), kMagic, 8);
  std::memcpy(file.data() + 8, &version, 4);
  std::memcpy(file.data() + 12, &reserved, 4);
  std::memcpy(file.data() + 16, &size, 8);
  std::memcpy(file.data() + 24, &hash, 8);
  return file;
}

Scene decode_vsr(std::span<const uint8_t> bytes, const std::string& name) {
  if (bytes.size() < kHeaderSize || std::memcmp(bytes.data(), kMagic, 8) != 0) {
    throw Error(name + ": not a Versor scene file (.vsr)");
  }
  uint32_t version;
  uint64_t size, hash;
  std::memcpy(&version, bytes.data() + 8, 4);
  std::memcpy(&size, bytes.data() + 16, 8);
  std::memcpy(&hash, bytes.data() + 24, 8);
  if (version != kVsrVersion) {
    throw Error(name + ": .vsr version " + std::to_string(version) + ", this build reads version " +
                std::to_string(kVsrVersion) + " (convert the source file again)");
  }
  const std::span<const uint8_t> payload = bytes.subspan(kHeaderSize);
  if (payload.size() != size) {
    throw Error(name + ": truncated or padded: the header promises " + std::to_string(size) +
                " bytes of payload, the file has " + std::to_string(payload.size()));
  }
  if (fnv1a(payload) != hash) throw Error(name + ": checksum mismatch, the file is damaged");

  Reader r(payload, name);
  Scene scene;
  scene_fields(r, scene);
  if (!r.done()) throw Error(name + ": unexpected bytes after the scene");
  try {
    validate(scene);
  } catch (const Error& e) {
    throw Error(name + ": " + e.what());
  }
  return scene;
}
void save_vsr(const std::filesystem::path& file, const Scene& scene, VertexFormat format) {
  const std::vector<uint8_t> bytes = encode_vsr(scene, format);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write " + file.string());
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw Error("cannot write " + file.string() + " (disk full?)");
}

Scene load_vsr(const std::filesystem::path& file) {
  std::error_code error;
  if (!std::filesystem::exists(file, error)) throw Error(file.string() + ": no such file");
  if (!std::filesystem::is_regular_file(file, error))
    throw Error(file.string() + ": not a regular file");
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  const std::streamoff end = in ? std::streamoff(in.tellg()) : -1;
  if (end < 0) throw Error(file.string() + ": cannot be read");
  const auto size = static_cast<size_t>(end);
  std::vector<uint8_t> bytes(size);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size));
  if (!in) throw Error(file.string() + ": cannot be read");
  return decode_vsr(bytes, file.string());
}

}  // namespace versor
