#include "mutators.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <nlohmann/json.hpp>

#include "versor/error.h"
#include "versor/scene/vsr_format.h"

namespace versor::mutation {

namespace {

using json = nlohmann::json;

template <class T>
T pick(std::mt19937& random, std::initializer_list<T> values) {
  return *(values.begin() + std::uniform_int_distribution<size_t>(0, values.size() - 1)(random));
}

size_t below(std::mt19937& random, size_t n) {
  return n == 0 ? 0 : std::uniform_int_distribution<size_t>(0, n - 1)(random);
}

void leaves(const json& j, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) leaves(it.value(), at / it.key(), out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) leaves(j[i], at / i, out);
  }
}

// One change at a random place of the JSON tree, chosen by what the place holds.
std::string mutate_json(json& root, std::mt19937& random) {
  std::vector<json::json_pointer> places;
  leaves(root, json::json_pointer(), places);
  const json::json_pointer at = places[below(random, places.size())];
  json& value = root[at];
  const std::string key = at.empty() ? "" : at.back();
  const std::string where = at.to_string();
  if (!at.empty() && below(random, 12) == 0) {
    json& parent = root[at.parent_pointer()];
    if (parent.is_object())
      parent.erase(key);
    else if (parent.is_array() && !parent.empty())
      parent.erase(parent.begin() + long(std::stol(key)));
    return "removed " + where;
  }
  if (value.is_number_integer() || value.is_number_unsigned()) {
    const int64_t v = value.get<int64_t>();
    if (key == "componentType") {
      value = pick<int64_t>(random, {5120, 5121, 5122, 5123, 5125, 5126, 5124, 0});
    } else if (key == "mode") {
      value = pick<int64_t>(random, {0, 1, 2, 3, 4, 5, 6, 7});
    } else {
      value = pick<int64_t>(random, {0, 1, -1, v + 1, v - 1, v * 2, v + 1000, 255, 65535, 65536,
                                     int64_t(1) << 31, (int64_t(1) << 32) + v, 9999});
    }
    return where + " = " + value.dump();
  }
  if (value.is_number_float()) {
    const double v = value.get<double>();
    value = pick<double>(random, {0.0, -v, v * 1e6, 1e38, -1e38, 1e-38, 3.5e38, v + 0.5});
    return where + " = " + value.dump();
  }
  if (value.is_string()) {
    const std::string s = value.get<std::string>();
    if (key == "type")
      value = pick<std::string>(random,
                                {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4", "?"});
    else if (key == "uri" && s.rfind("data:", 0) == 0)
      value = pick<std::string>(
          random, {s.substr(0, s.size() / 2), "data:application/octet-stream;base64,AAAA",
                   "data:image/png;base64,iVBORw0KGgo=", "missing.bin"});
    else if (key == "uri")
      value = pick<std::string>(
          random, {"", "missing.bin", "../outside.bin", "/etc/passwd", s + "x", "%00"});
    else if (key == "interpolation")
      value = pick<std::string>(random, {"STEP", "LINEAR", "CUBICSPLINE", "SPLINE"});
    else if (key == "path")
      value = pick<std::string>(random, {"translation", "rotation", "scale", "weights", "pointer"});
    else
      value = pick<std::string>(random,
                                {"", "BLEND", "MASK", "image/ktx2", "perspective", "orthographic"});
    return where + " = " + value.dump().substr(0, 60);
  }
  if (value.is_array() && !value.empty()) {
    if (below(random, 2) == 0)
      value.push_back(value[below(random, value.size())]);
    else
      value.erase(value.begin() + long(below(random, value.size())));
    return "resized " + where;
  }
  if (value.is_boolean()) {
    value = !value.get<bool>();
    return "toggled " + where;
  }
  return "unchanged " + where;
}

void flip_bytes(Bytes& bytes, size_t from, std::mt19937& random) {
  if (bytes.size() <= from) return;
  for (size_t n = 1 + below(random, 8); n > 0; --n) {
    const size_t i = from + below(random, bytes.size() - from);
    bytes[i] = pick<uint8_t>(
        random, {0x00, 0xff, 0x7f, 0x80, uint8_t(bytes[i] ^ (1u << below(random, 8)))});
  }
}

void put32(Bytes& b, uint32_t v) {
  for (int i = 0; i < 4; ++i) b.push_back(uint8_t(v >> (8 * i)));
}

uint32_t get32(const Bytes& b, size_t at) {
  uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

}  // namespace

Mutant mutate_gltf(const Bytes& file, bool binary, std::vector<Bytes>& sidecars,
                   std::mt19937& random) {
  std::string text;
  Bytes bin;
  if (binary) {
    const uint32_t length = get32(file, 12);
    text.assign(file.begin() + 20, file.begin() + 20 + length);
    const size_t bin_at = 20 + length;
    if (file.size() >= bin_at + 8) bin.assign(file.begin() + long(bin_at) + 8, file.end());
  } else {
    text.assign(file.begin(), file.end());
  }
  json root = json::parse(text);
  Mutant m;
  const size_t changes = 1 + below(random, 3);
  for (size_t c = 0; c < changes; ++c) {
    const size_t what = below(random, 10);
    if (what < 7) {
      m.description += mutate_json(root, random) + "; ";
    } else if (binary && !bin.empty()) {
      flip_bytes(bin, 0, random);
      m.description += "bytes of the BIN chunk; ";
    } else if (!sidecars.empty()) {
      const size_t s = below(random, sidecars.size());
      if (below(random, 3) == 0)
        sidecars[s].resize(below(random, sidecars[s].size() + 1));
      else
        flip_bytes(sidecars[s], 0, random);
      m.description += "bytes of sidecar " + std::to_string(s) + "; ";
    } else {
      m.description += mutate_json(root, random) + "; ";
    }
  }
  std::string out = root.dump();
  if (!binary) {
    m.bytes.assign(out.begin(), out.end());
    return m;
  }
  while (out.size() % 4) out += ' ';
  while (bin.size() % 4) bin.push_back(0);
  const uint32_t total = uint32_t(12 + 8 + out.size() + (bin.empty() ? 0 : 8 + bin.size()));
  m.bytes.insert(m.bytes.end(), {'g', 'l', 'T', 'F'});
  put32(m.bytes, 2);
  put32(m.bytes, total);
  put32(m.bytes, uint32_t(out.size()));
  put32(m.bytes, 0x4E4F534A);  // JSON
  m.bytes.insert(m.bytes.end(), out.begin(), out.end());
  if (!bin.empty()) {
    put32(m.bytes, uint32_t(bin.size()));
    put32(m.bytes, 0x004E4942);  // BIN
    m.bytes.insert(m.bytes.end(), bin.begin(), bin.end());
  }
  return m;
}

namespace {

// One change to a decoded scene: an index, a count or a number.
std::string mutate_scene(Scene& s, std::mt19937& random) {
  const int32_t bad =
      pick<int32_t>(random, {-2, -1, 0, 1, 2, 9999, std::numeric_limits<int32_t>::max()});
  const float number = pick<float>(random, {NAN, INFINITY, -INFINITY, 0.0f, -1.0f, 1e30f, 1e-30f});
  switch (below(random, 14)) {
    case 0:
      if (s.instances.empty()) break;
      s.instances[below(random, s.instances.size())].node = bad;
      return "an instance's node = " + std::to_string(bad);
    case 1:
      if (s.instances.empty()) break;
      s.instances[below(random, s.instances.size())].mesh = uint32_t(bad);
      return "an instance's mesh = " + std::to_string(uint32_t(bad));
    case 2:
      if (s.instances.empty()) break;
      s.instances[below(random, s.instances.size())].skin = bad;
      return "an instance's skin = " + std::to_string(bad);
    case 3:
      if (s.nodes.empty()) break;
      pick<int32_t*>(random, {&s.nodes[below(random, s.nodes.size())].parent,
                              &s.nodes[below(random, s.nodes.size())].camera,
                              &s.nodes[below(random, s.nodes.size())].light})[0] = bad;
      return "a node's parent, camera or light = " + std::to_string(bad);
    case 4:
      if (s.lights.empty()) break;
      s.lights[below(random, s.lights.size())].node = bad;
      return "a light's node = " + std::to_string(bad);
    case 5:
      if (s.cameras.empty()) break;
      s.cameras[below(random, s.cameras.size())].node = bad;
      return "a camera's node = " + std::to_string(bad);
    case 6:
      if (s.skins.empty()) break;
      {
        Skin& skin = s.skins[below(random, s.skins.size())];
        if (below(random, 2) == 0 && !skin.joints.empty()) {
          skin.joints[below(random, skin.joints.size())] = bad;
          return "a joint = " + std::to_string(bad);
        }
        skin.joints.resize(below(random, skin.joints.size() + 1));
        return "a skin's joint count = " + std::to_string(skin.joints.size());
      }
    case 7:
      if (s.animations.empty() || s.animations[0].channels.empty()) break;
      {
        AnimationChannel& c =
            s.animations[0].channels[below(random, s.animations[0].channels.size())];
        if (below(random, 2) == 0) {
          c.node = bad;
          return "a channel's node = " + std::to_string(bad);
        }
        if (!c.values.empty()) c.values[below(random, c.values.size())].x = number;
        return "a key value = " + std::to_string(number);
      }
    case 8:
      if (s.textures.empty()) break;
      s.textures[below(random, s.textures.size())].image = uint32_t(bad);
      return "a texture's image = " + std::to_string(uint32_t(bad));
    case 9:
      if (s.materials.empty()) break;
      {
        Material& m = s.materials[below(random, s.materials.size())];
        if (below(random, 2) == 0) {
          m.base_color_texture.texture = bad;
          return "a material's texture = " + std::to_string(bad);
        }
        m.normal_texture.uv_set = uint32_t(below(random, 3));
        m.normal_texture.texture = 0;
        return "a material's normal texture uses TEXCOORD_" +
               std::to_string(m.normal_texture.uv_set);
      }
    case 10:
      if (s.meshes.empty()) break;
      {
        Mesh& m = s.meshes[below(random, s.meshes.size())];
        if (!m.indices.empty() && below(random, 2) == 0) {
          m.indices[below(random, m.indices.size())] = uint32_t(bad);
          return "an index = " + std::to_string(uint32_t(bad));
        }
        if (!m.influences[0].joints.empty()) {
          m.influences[0].joints[below(random, m.influences[0].joints.size())].x = uint16_t(bad);
          return "a vertex joint = " + std::to_string(uint16_t(bad));
        }
        m.uv_sets[0].resize(below(random, m.uv_sets[0].size() + 1));
        return "a mesh's UV count = " + std::to_string(m.uv_sets[0].size());
      }
    case 11:
      if (s.nodes.empty()) break;
      pick<float*>(random, {&s.nodes[below(random, s.nodes.size())].local.scale,
                            &s.nodes[below(random, s.nodes.size())].world.position.y,
                            &s.nodes[below(random, s.nodes.size())].rest.scale.x})[0] = number;
      return "a node's number = " + std::to_string(number);
    case 12:
      pick<float*>(random, {&s.camera.fov_y, &s.camera.near_plane,
                            &s.camera.camera_to_world.scale})[0] = number;
      return "the camera's number = " + std::to_string(number);
    case 13:
      if (s.meshes.empty()) break;
      {
        Mesh& m = s.meshes[below(random, s.meshes.size())];
        if (m.positions.empty()) break;
        m.positions[below(random, m.positions.size())].z = number;
        return "a position = " + std::to_string(number);
      }
  }
  s.ambient.x = number;
  return "the ambient colour = " + std::to_string(number);
}

}  // namespace

Mutant mutate_vsr(const Bytes& file, std::mt19937& random) {
  Mutant m;
  if (below(random, 4) != 0) {
    Scene scene = decode_vsr(file, "seed.vsr");
    const size_t changes = 1 + below(random, 3);
    for (size_t c = 0; c < changes; ++c) m.description += mutate_scene(scene, random) + "; ";
    try {
      m.bytes = encode_vsr(scene);
      return m;
    } catch (const Error& e) {
      m.description += std::string("(not encodable: ") + e.what() + ") ";
    }
  }
  // Bytes of the payload, with the header's size and checksum fixed up.
  m.bytes = file;
  flip_bytes(m.bytes, 32, random);
  if (below(random, 4) == 0) m.bytes.resize(32 + below(random, m.bytes.size() - 32));
  const uint64_t payload = m.bytes.size() - 32;
  uint64_t hash = 14695981039346656037ull;
  for (size_t i = 32; i < m.bytes.size(); ++i) hash = (hash ^ m.bytes[i]) * 1099511628211ull;
  std::memcpy(m.bytes.data() + 16, &payload, 8);
  std::memcpy(m.bytes.data() + 24, &hash, 8);
  m.description += "payload bytes";
  return m;
}

}  // namespace versor::mutation
