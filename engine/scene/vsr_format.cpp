#include "versor/scene/vsr_format.h"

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

class Writer {
 public:
  std::vector<uint8_t> bytes;

  template <class T>
  void pod(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  void u32(uint32_t v) { pod(v); }
  void i32(int32_t v) { pod(v); }
  void f32(float v) { pod(v); }
  void str(const std::string& s) {
    pod(uint64_t(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
  }
  template <class T>
  void array(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    pod(uint64_t(values.size()));
    const auto* p = reinterpret_cast<const uint8_t*>(values.data());
    bytes.insert(bytes.end(), p, p + values.size() * sizeof(T));
  }
  void spatial(const Spatial& s) {
    pod(to_vec4(s.rotation));
    pod(vec4(s.position, s.scale));
  }
};

class Reader {
 public:
  Reader(std::span<const uint8_t> bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  template <class T>
  T pod(const char* what) {
    T value;
    need(sizeof(T), what);
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  uint32_t u32(const char* what) { return pod<uint32_t>(what); }
  int32_t i32(const char* what) { return pod<int32_t>(what); }
  float f32(const char* what) { return pod<float>(what); }
  std::string str(const char* what) {
    const uint64_t n = count(1, what);
    std::string s(reinterpret_cast<const char*>(bytes_.data() + at_), n);
    at_ += n;
    return s;
  }
  template <class T>
  std::vector<T> array(const char* what) {
    const uint64_t n = count(sizeof(T), what);
    std::vector<T> values(n);
    if (n) std::memcpy(values.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return values;
  }
  Spatial spatial(const char* what) {
    const vec4 r = pod<vec4>(what), p = pod<vec4>(what);
    return Spatial{from_vec4(r), vec3(p), p.w};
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
  const std::string& name() const { return name_; }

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

void write_influences(Writer& w, const CompactInfluences& set) {
  w.u32(set.wide_joints ? 1u : 0u);
  w.array(set.joints);
  w.array(set.joints_wide);
  w.array(set.weights);
}

// Whether a compact file can hold `m`'s reference NORMAL/TANGENT as octahedral directions: unit
// vectors (the direction is all that is kept) whose tangent handedness is the frame's (kept once).
bool octahedral_reference(const Mesh& m) {
  const auto unit = [](const vec3& v) { return std::abs(glm::length(v) - 1.0f) < 1e-3f; };
  for (size_t v = 0; v < m.reference_normals.size(); ++v)
    if (!unit(m.reference_normals[v])) return false;
  for (size_t v = 0; v < m.reference_tangents.size(); ++v) {
    const vec4& t = m.reference_tangents[v];
    if (!unit(vec3(t)) || t.w != m.frames[v].handedness) return false;
  }
  return true;
}

// The reference pipeline's streams: float in a float file; octahedral (4 bytes each instead of 12
// and 16) in a compact one where octahedral_reference allows.
void write_reference_frames(Writer& w, const Mesh& m, VertexFormat format) {
  const bool octahedral = format == VertexFormat::compact && octahedral_reference(m);
  w.u32(octahedral ? kOctahedralReference : kFloatReference);
  if (!octahedral) {
    w.array(m.reference_normals);
    w.array(m.reference_tangents);
    return;
  }
  std::vector<uint32_t> normals, tangents;
  for (const vec3& n : m.reference_normals) normals.push_back(encode_octahedral(n));
  for (const vec4& t : m.reference_tangents) tangents.push_back(encode_octahedral(vec3(t)));
  w.array(normals);
  w.array(tangents);
}

// 16-bit where the vertex count allows.
void write_indices(Writer& w, const Mesh& m) {
  if (m.vertex_count() <= size_t(std::numeric_limits<uint16_t>::max()) + 1) {
    w.u32(2);
    w.array(std::vector<uint16_t>(m.indices.begin(), m.indices.end()));
  } else {
    w.u32(4);
    w.array(m.indices);
  }
}

void write_mesh(Writer& w, const Mesh& m, VertexFormat format) {
  w.str(m.name);
  w.u32(format == VertexFormat::compact ? kCompactMesh : kFloatMesh);
  if (format == VertexFormat::compact) {
    const CompactVertices compact = compact_vertices(m);
    w.pod(compact.ranges);
    w.array(compact.vertices);
    for (size_t s = 1, stream = 0; s < kUvSetCount; ++s)
      w.array(m.uv_sets[s].empty() ? std::vector<uint32_t>{} : compact.extra_uvs[stream++]);
    w.array(m.colors);
    write_influences(w, compact.influences);
    write_influences(w, compact.influences1);
  } else {
    std::vector<vec4> positions(m.vertex_count()), frames(m.vertex_count());
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      positions[v] = vec4(m.positions[v], m.frames[v].handedness);
      frames[v] = to_vec4(m.frames[v].rotation);
    }
    w.array(positions);
    w.array(frames);
    for (const std::vector<vec2>& uvs : m.uv_sets) w.array(uvs);
    w.array(m.colors);
    w.array(m.joints);
    w.array(m.weights);
    w.array(m.joints1);
    w.array(m.weights1);
  }
  write_reference_frames(w, m, format);
  write_indices(w, m);
  w.pod(uint64_t(m.targets.size()));
  for (const MorphTarget& t : m.targets) {
    w.array(t.positions);
    w.array(t.normals);
    w.array(t.tangents);
  }
  w.array(m.target_weights);
}

CompactInfluences read_influences(Reader& r, const std::string& mesh, size_t vertices) {
  CompactInfluences set;
  set.wide_joints = r.u32("mesh influence joint width") != 0;
  set.joints = r.array<uint8_t>("mesh joints");
  set.joints_wide = r.array<uint16_t>("mesh wide joints");
  set.weights = r.array<uint8_t>("mesh weights");
  const size_t n = set.weights.empty() ? 0 : 4 * vertices;
  const size_t joints = set.wide_joints ? set.joints_wide.size() : set.joints.size();
  const size_t other = set.wide_joints ? set.joints.size() : set.joints_wide.size();
  if (set.weights.size() != n || joints != n || other != 0)
    throw Error(r.name() + ": mesh '" + mesh + "': skin influences do not match the vertices");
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
    if (stream.size() != n)
      throw Error(r.name() + ": mesh '" + m.name + "': " + uv_set_name(s) +
                  " does not match the vertices");
    has_set[s] = true;
    compact.extra_uvs.push_back(std::move(stream));
  }
  m.colors = r.array<vec4>("mesh colours");
  compact.influences = read_influences(r, m.name, n);
  compact.influences1 = read_influences(r, m.name, n);
  if (compact.influences.weights.empty() && !compact.influences1.weights.empty())
    throw Error(r.name() + ": mesh '" + m.name +
                "': a second set of skin influences without a first");
  m.positions.resize(n);
  m.frames.resize(n);
  for (size_t s = 0; s < kUvSetCount; ++s)
    if (has_set[s]) m.uv_sets[s].resize(n);
  if (!compact.influences.weights.empty()) {
    m.joints.resize(n);
    m.weights.resize(n);
  }
  if (!compact.influences1.weights.empty()) {
    m.joints1.resize(n);
    m.weights1.resize(n);
  }
  m = decode_compact_vertices(m, compact);
}

void read_reference_frames(Reader& r, Mesh& m) {
  const uint32_t encoding = r.u32("mesh reference frame encoding");
  if (encoding == kFloatReference) {
    m.reference_normals = r.array<vec3>("mesh reference normals");
    m.reference_tangents = r.array<vec4>("mesh reference tangents");
    return;
  }
  if (encoding != kOctahedralReference)
    throw Error(r.name() + ": mesh '" + m.name + "': unknown reference frame encoding " +
                std::to_string(encoding));
  const auto normals = r.array<uint32_t>("mesh reference normals");
  const auto tangents = r.array<uint32_t>("mesh reference tangents");
  const size_t n = m.vertex_count();
  if ((!normals.empty() && normals.size() != n) || (!tangents.empty() && tangents.size() != n))
    throw Error(r.name() + ": mesh '" + m.name + "': reference frames do not match the vertices");
  for (const uint32_t code : normals) m.reference_normals.push_back(decode_octahedral(code));
  for (size_t v = 0; v < tangents.size(); ++v)
    m.reference_tangents.push_back(vec4(decode_octahedral(tangents[v]), m.frames[v].handedness));
}

void read_indices(Reader& r, Mesh& m) {
  const uint32_t width = r.u32("mesh index width");
  if (width == 2) {
    const auto narrow = r.array<uint16_t>("mesh indices");
    m.indices.assign(narrow.begin(), narrow.end());
  } else if (width == 4) {
    m.indices = r.array<uint32_t>("mesh indices");
  } else {
    throw Error(r.name() + ": mesh '" + m.name + "': index width " + std::to_string(width) +
                " (2 or 4 bytes)");
  }
}

Mesh read_mesh(Reader& r) {
  Mesh m;
  m.name = r.str("mesh name");
  const uint32_t format = r.u32("mesh vertex format");
  if (format == kCompactMesh) {
    read_compact_vertices(r, m);
  } else if (format == kFloatMesh) {
    const auto positions = r.array<vec4>("mesh positions");
    const auto frames = r.array<vec4>("mesh frames");
    if (frames.size() != positions.size())
      throw Error(r.name() + ": mesh '" + m.name + "': frame and position counts differ");
    for (size_t v = 0; v < positions.size(); ++v) {
      m.positions.push_back(vec3(positions[v]));
      m.frames.push_back(TangentFrame{from_vec4(frames[v]), positions[v].w});
    }
    for (size_t s = 0; s < kUvSetCount; ++s) {
      const std::string what = "mesh uvs" + (s == 0 ? std::string() : std::to_string(s));
      m.uv_sets[s] = r.array<vec2>(what.c_str());
    }
    m.colors = r.array<vec4>("mesh colours");
    m.joints = r.array<u16vec4>("mesh joints");
    m.weights = r.array<vec4>("mesh weights");
    m.joints1 = r.array<u16vec4>("mesh joints1");
    m.weights1 = r.array<vec4>("mesh weights1");
  } else {
    throw Error(r.name() + ": mesh '" + m.name + "': unknown vertex format " +
                std::to_string(format));
  }
  read_reference_frames(r, m);
  read_indices(r, m);
  for (uint64_t k = r.count(24, "morph targets"); k > 0; --k) {
    MorphTarget t;
    t.positions = r.array<vec3>("morph target positions");
    t.normals = r.array<vec3>("morph target normals");
    t.tangents = r.array<vec3>("morph target tangents");
    m.targets.push_back(std::move(t));
  }
  m.target_weights = r.array<float>("morph target weights");
  return m;
}

void write_texture_ref(Writer& w, const TextureRef& t) {
  w.i32(t.texture);
  w.u32(t.uv_set);
  w.pod(t.transform.offset);
  w.f32(t.transform.rotation);
  w.pod(t.transform.scale);
}

TextureRef read_texture_ref(Reader& r) {
  TextureRef t;
  t.texture = r.i32("material texture");
  t.uv_set = r.u32("material texture");
  t.transform.offset = r.pod<vec2>("texture transform");
  t.transform.rotation = r.f32("texture transform");
  t.transform.scale = r.pod<vec2>("texture transform");
  return t;
}

void write_camera(Writer& w, const Camera& c) {
  w.spatial(c.camera_to_world);
  w.f32(c.fov_y);
  w.f32(c.near_plane);
  w.u32(c.orthographic ? 1 : 0);
  w.f32(c.half_height);
  w.f32(c.far_plane);
}

Camera read_camera(Reader& r) {
  Camera c;
  c.camera_to_world = r.spatial("camera");
  c.fov_y = r.f32("camera fov");
  c.near_plane = r.f32("camera near plane");
  c.orthographic = r.u32("camera projection") != 0;
  c.half_height = r.f32("camera height");
  c.far_plane = r.f32("camera far plane");
  return c;
}

}  // namespace

std::vector<uint8_t> encode_vsr(const Scene& scene, VertexFormat format) {
  Writer w;
  w.bytes.resize(kHeaderSize);  // filled in at the end, once the payload's size and hash are known
  w.str(scene.name);
  w.pod(uint64_t(scene.meshes.size()));
  for (const Mesh& m : scene.meshes) write_mesh(w, m, format);
  // Levels of detail: per mesh, its coarser levels (mesh index, error).
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const std::vector<MeshLevel> none;
    const auto& levels = m < scene.levels_of_detail.size() ? scene.levels_of_detail[m] : none;
    w.pod(uint64_t(levels.size()));
    for (const MeshLevel& level : levels) {
      w.u32(level.mesh);
      w.f32(level.error);
    }
  }
  w.pod(uint64_t(scene.materials.size()));
  for (const Material& m : scene.materials) {
    w.str(m.name);
    w.pod(vec4(m.base_color, m.opacity));
    write_texture_ref(w, m.base_color_texture);
    write_texture_ref(w, m.normal_texture);
    w.f32(m.normal_scale);
    w.f32(m.metallic);
    w.f32(m.roughness);
    write_texture_ref(w, m.metallic_roughness_texture);
    write_texture_ref(w, m.occlusion_texture);
    w.f32(m.occlusion_strength);
    w.pod(m.emissive);
    write_texture_ref(w, m.emissive_texture);
    w.u32(uint32_t(m.alpha_mode));
    w.f32(m.alpha_cutoff);
    w.f32(m.anisotropy_strength);
    w.f32(m.anisotropy_rotation);
    write_texture_ref(w, m.anisotropy_texture);
    w.f32(m.specular);
    w.f32(m.shininess);
    w.f32(m.normal_strength);
    w.u32(uint32_t(m.pattern));
    w.f32(m.pattern_cells);
    w.f32(m.checker_contrast);
    w.u32(m.double_sided ? 1 : 0);
  }
  w.pod(uint64_t(scene.textures.size()));
  for (const Texture& t : scene.textures) {
    w.u32(t.image);
    w.i32(t.sampler);
  }
  w.pod(uint64_t(scene.samplers.size()));
  for (const Sampler& s : scene.samplers) {
    w.u32(uint32_t(s.mag));
    w.u32(uint32_t(s.min));
    w.u32(s.mipmaps ? 1 : 0);
    w.u32(uint32_t(s.mip));
    w.u32(uint32_t(s.wrap_u));
    w.u32(uint32_t(s.wrap_v));
  }
  w.pod(uint64_t(scene.images.size()));
  for (const ImageData& i : scene.images) {
    w.str(i.name);
    w.array(i.encoded);
  }
  w.pod(uint64_t(scene.nodes.size()));
  for (const Node& n : scene.nodes) {
    w.str(n.name);
    w.i32(n.parent);
    w.spatial(n.local);
    w.spatial(n.world);
    w.u32(n.mirrored ? 1 : 0);
    w.i32(n.camera);
    w.i32(n.light);
    w.pod(n.rest.translation);
    w.pod(to_vec4(n.rest.rotation));
    w.pod(n.rest.scale);
    w.array(n.rest_weights);
  }
  w.pod(uint64_t(scene.instances.size()));
  for (const Instance& i : scene.instances) {
    w.str(i.name);
    w.u32(i.mesh);
    w.u32(i.material);
    w.spatial(i.node_to_world);
    w.i32(i.node);
    w.i32(i.skin);
    w.pod(uint64_t(i.copies.size()));
    for (const Spatial& copy : i.copies) w.spatial(copy);
  }
  w.pod(uint64_t(scene.points_and_lines.size()));
  for (const PointsOrLines& p : scene.points_and_lines) {
    w.str(p.name);
    w.u32(uint32_t(p.kind));
    w.array(p.positions);
    w.array(p.colors);
    w.array(p.indices);
    w.u32(p.material);
    w.i32(p.node);
    w.spatial(p.node_to_world);
    w.pod(uint64_t(p.copies.size()));
    for (const Spatial& copy : p.copies) w.spatial(copy);
  }
  w.pod(uint64_t(scene.cameras.size()));
  for (const SceneCamera& c : scene.cameras) {
    w.str(c.name);
    w.i32(c.node);
    write_camera(w, c.camera);
    w.f32(c.aspect_ratio);
  }
  w.pod(uint64_t(scene.lights.size()));
  for (const PunctualLight& l : scene.lights) {
    w.str(l.name);
    w.u32(uint32_t(l.type));
    w.pod(l.color);
    w.f32(l.intensity);
    w.f32(l.range);
    w.f32(l.inner_cone);
    w.f32(l.outer_cone);
    w.i32(l.node);
    w.pod(l.position);
    w.pod(l.direction);
  }
  w.pod(uint64_t(scene.skins.size()));
  for (const Skin& skin : scene.skins) {
    w.str(skin.name);
    w.array(skin.joints);
    w.pod(uint64_t(skin.inverse_bind.size()));
    for (const Spatial& s : skin.inverse_bind) w.spatial(s);
  }
  w.pod(uint64_t(scene.animations.size()));
  for (const Animation& a : scene.animations) {
    w.str(a.name);
    w.f32(a.start);
    w.f32(a.end);
    w.pod(uint64_t(a.channels.size()));
    for (const AnimationChannel& c : a.channels) {
      w.i32(c.node);
      w.u32(uint32_t(c.path));
      w.u32(uint32_t(c.interpolation));
      w.array(c.times);
      w.array(c.values);
      w.array(c.weights);
      w.u32(c.weight_count);
    }
  }
  write_camera(w, scene.camera);
  w.pod(scene.light.direction_to_light);
  w.pod(scene.light.color);
  w.pod(scene.ambient);
  w.u32(uint32_t(scene.shading));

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
  scene.name = r.str("scene name");
  for (uint64_t n = r.count(8, "meshes"); n > 0; --n) scene.meshes.push_back(read_mesh(r));
  scene.levels_of_detail.resize(scene.meshes.size());
  for (std::vector<MeshLevel>& levels : scene.levels_of_detail) {
    for (uint64_t n = r.count(8, "levels of detail"); n > 0; --n) {
      MeshLevel level;
      level.mesh = r.u32("level of detail mesh");
      level.error = r.f32("level of detail error");
      levels.push_back(level);
    }
  }
  for (uint64_t n = r.count(8, "materials"); n > 0; --n) {
    Material m;
    m.name = r.str("material name");
    const vec4 color = r.pod<vec4>("material colour");
    m.base_color = vec3(color);
    m.opacity = color.w;
    m.base_color_texture = read_texture_ref(r);
    m.normal_texture = read_texture_ref(r);
    m.normal_scale = r.f32("material");
    m.metallic = r.f32("material");
    m.roughness = r.f32("material");
    m.metallic_roughness_texture = read_texture_ref(r);
    m.occlusion_texture = read_texture_ref(r);
    m.occlusion_strength = r.f32("material");
    m.emissive = r.pod<vec3>("material emissive");
    m.emissive_texture = read_texture_ref(r);
    const uint32_t alpha_mode = r.u32("material");
    if (alpha_mode > uint32_t(AlphaMode::blend))
      throw Error(name + ": material '" + m.name + "' has an unknown alpha mode");
    m.alpha_mode = AlphaMode(alpha_mode);
    m.alpha_cutoff = r.f32("material");
    m.anisotropy_strength = r.f32("material");
    m.anisotropy_rotation = r.f32("material");
    m.anisotropy_texture = read_texture_ref(r);
    m.specular = r.f32("material");
    m.shininess = r.f32("material");
    m.normal_strength = r.f32("material");
    const uint32_t pattern = r.u32("material");
    if (pattern > uint32_t(NormalPattern::bumps))
      throw Error(name + ": material '" + m.name + "' has an unknown pattern");
    m.pattern = NormalPattern(pattern);
    m.pattern_cells = r.f32("material");
    m.checker_contrast = r.f32("material");
    m.double_sided = r.u32("material") != 0;
    scene.materials.push_back(m);
  }
  for (uint64_t n = r.count(8, "textures"); n > 0; --n) {
    Texture t;
    t.image = r.u32("texture");
    t.sampler = r.i32("texture");
    scene.textures.push_back(t);
  }
  for (uint64_t n = r.count(24, "samplers"); n > 0; --n) {
    Sampler s;
    const uint32_t mag = r.u32("sampler"), min = r.u32("sampler"), mipmaps = r.u32("sampler");
    const uint32_t mip = r.u32("sampler");
    const uint32_t wrap_u = r.u32("sampler"), wrap_v = r.u32("sampler");
    if (mag > 1 || min > 1 || mip > 1 || wrap_u > 2 || wrap_v > 2)
      throw Error(name + ": a sampler has unknown modes");
    s.mag = Filter(mag), s.min = Filter(min), s.mipmaps = mipmaps != 0, s.mip = Filter(mip),
    s.wrap_u = Wrap(wrap_u), s.wrap_v = Wrap(wrap_v);
    scene.samplers.push_back(s);
  }
  for (uint64_t n = r.count(16, "images"); n > 0; --n) {
    ImageData image;
    image.name = r.str("image name");
    image.encoded = r.array<uint8_t>("image data");
    scene.images.push_back(std::move(image));
  }
  for (uint64_t n = r.count(8, "nodes"); n > 0; --n) {
    Node node;
    node.name = r.str("node name");
    node.parent = r.i32("node");
    node.local = r.spatial("node");
    node.world = r.spatial("node");
    node.mirrored = r.u32("node") != 0;
    node.camera = r.i32("node");
    node.light = r.i32("node");
    node.rest.translation = r.pod<vec3>("node");
    node.rest.rotation = from_vec4(r.pod<vec4>("node"));
    node.rest.scale = r.pod<vec3>("node");
    node.rest_weights = r.array<float>("node morph weights");
    node.weights = node.rest_weights;
    node.pose = node.rest;
    if (node.parent >= int32_t(scene.nodes.size()) || node.parent < -1)
      throw Error(name + ": node '" + node.name + "' has a bad parent");
    scene.nodes.push_back(node);
  }
  for (uint64_t n = r.count(8, "instances"); n > 0; --n) {
    Instance i;
    i.name = r.str("instance name");
    i.mesh = r.u32("instance");
    i.material = r.u32("instance");
    i.node_to_world = r.spatial("instance");
    i.node = r.i32("instance");
    i.skin = r.i32("instance");
    for (uint64_t k = r.count(32, "instance copies"); k > 0; --k)
      i.copies.push_back(r.spatial("instance copy"));
    scene.instances.push_back(i);
  }
  for (uint64_t n = r.count(8, "points and lines"); n > 0; --n) {
    PointsOrLines p;
    p.name = r.str("points or lines name");
    const uint32_t kind = r.u32("points or lines");
    if (kind > uint32_t(PrimitiveKind::lines))
      throw Error(name + ": '" + p.name + "' is neither points nor lines");
    p.kind = PrimitiveKind(kind);
    p.positions = r.array<vec3>("points or lines positions");
    p.colors = r.array<vec4>("points or lines colours");
    p.indices = r.array<uint32_t>("points or lines indices");
    p.material = r.u32("points or lines");
    p.node = r.i32("points or lines");
    p.node_to_world = r.spatial("points or lines");
    for (uint64_t k = r.count(32, "points or lines copies"); k > 0; --k)
      p.copies.push_back(r.spatial("points or lines copy"));
    scene.points_and_lines.push_back(std::move(p));
  }
  for (uint64_t n = r.count(8, "cameras"); n > 0; --n) {
    SceneCamera c;
    c.name = r.str("camera name");
    c.node = r.i32("camera");
    c.camera = read_camera(r);
    c.aspect_ratio = r.f32("camera");
    scene.cameras.push_back(c);
  }
  for (uint64_t n = r.count(8, "lights"); n > 0; --n) {
    PunctualLight l;
    l.name = r.str("light name");
    const uint32_t type = r.u32("light");
    if (type > uint32_t(LightType::spot))
      throw Error(name + ": light '" + l.name + "' has an unknown type");
    l.type = LightType(type);
    l.color = r.pod<vec3>("light");
    l.intensity = r.f32("light");
    l.range = r.f32("light");
    l.inner_cone = r.f32("light");
    l.outer_cone = r.f32("light");
    l.node = r.i32("light");
    l.position = r.pod<vec3>("light");
    l.direction = r.pod<vec3>("light");
    scene.lights.push_back(l);
  }
  for (uint64_t n = r.count(8, "skins"); n > 0; --n) {
    Skin skin;
    skin.name = r.str("skin name");
    skin.joints = r.array<int32_t>("skin joints");
    for (uint64_t j = r.count(32, "inverse bind spatials"); j > 0; --j)
      skin.inverse_bind.push_back(r.spatial("skin"));
    scene.skins.push_back(std::move(skin));
  }
  for (uint64_t n = r.count(8, "animations"); n > 0; --n) {
    Animation a;
    a.name = r.str("animation name");
    a.start = r.f32("animation");
    a.end = r.f32("animation");
    for (uint64_t c = r.count(8, "animation channels"); c > 0; --c) {
      AnimationChannel channel;
      channel.node = r.i32("animation channel");
      const uint32_t path = r.u32("animation channel"), interpolation = r.u32("animation channel");
      if (path > uint32_t(AnimationPath::weights) ||
          interpolation > uint32_t(Interpolation::cubic_spline))
        throw Error(name + ": animation '" + a.name + "' has a channel of unknown kind");
      channel.path = AnimationPath(path);
      channel.interpolation = Interpolation(interpolation);
      channel.times = r.array<float>("animation key times");
      channel.values = r.array<vec4>("animation key values");
      channel.weights = r.array<float>("animation key weights");
      channel.weight_count = r.u32("animation channel");
      a.channels.push_back(std::move(channel));
    }
    scene.animations.push_back(std::move(a));
  }
  scene.camera = read_camera(r);
  scene.light.direction_to_light = r.pod<vec3>("default light");
  scene.light.color = r.pod<vec3>("default light");
  scene.ambient = r.pod<vec3>("ambient");
  const uint32_t shading = r.u32("shading model");
  if (shading > uint32_t(ShadingModel::pbr)) throw Error(name + ": unknown shading model");
  scene.shading = ShadingModel(shading);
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
