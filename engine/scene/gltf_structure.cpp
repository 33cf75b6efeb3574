#include "gltf_structure.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_extensions.h"
#include "versor/error.h"

namespace versor::gltf {

namespace {

using json = nlohmann::json;

class Checker {
 public:
  explicit Checker(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
    throw Error(file_ + ": " + pointer + " " + problem);
  }

  static const char* kind(const json& j) {
    switch (j.type()) {
      case json::value_t::object:
        return "an object";
      case json::value_t::array:
        return "an array";
      case json::value_t::string:
        return "a string";
      case json::value_t::boolean:
        return "a boolean";
      case json::value_t::null:
        return "null";
      default:
        return j.is_number() ? "a number" : "something else";
    }
  }

  void object(const json& j, const std::string& p) const {
    if (!j.is_object()) fail(p, std::string("is ") + kind(j) + ", expected an object");
  }
  void array(const json& j, const std::string& p) const {
    if (!j.is_array()) fail(p, std::string("is ") + kind(j) + ", expected an array");
  }
  void index(const json& j, const std::string& p) const {
    if (!j.is_number_integer() || j.get<int64_t>() < 0) fail(p, "must be a non-negative integer");
  }
  void number(const json& j, const std::string& p) const {
    if (!j.is_number()) fail(p, std::string("is ") + kind(j) + ", expected a number");
  }
  void string(const json& j, const std::string& p) const {
    if (!j.is_string()) fail(p, std::string("is ") + kind(j) + ", expected a string");
  }
  void numbers(const json& j, const std::string& p, size_t count) const {
    array(j, p);
    if (j.size() != count) fail(p, "must have " + std::to_string(count) + " numbers");
    for (size_t i = 0; i < j.size(); ++i) number(j[i], p + "/" + std::to_string(i));
  }

  // Checks the members every glTF object may have, then each listed member if present.
  template <class Each>
  void members(const json& j, const std::string& p, Each&& each) const {
    object(j, p);
    if (j.contains("name")) string(j["name"], p + "/name");
    if (j.contains("extensions")) object(j["extensions"], p + "/extensions");
    for (auto it = j.begin(); it != j.end(); ++it) each(it.key(), it.value(), p + "/" + it.key());
  }

  void texture_info(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "index" || key == "texCoord") index(v, q);
      if (key == "scale" || key == "strength") number(v, q);
    });
    if (!j.contains("index")) fail(p, "has no index");
    if (j.contains("extensions")) {
      for (auto it = j["extensions"].begin(); it != j["extensions"].end(); ++it) {
        object(it.value(), p + "/extensions/" + it.key());
      }
    }
  }

  void list(const json& root, const char* name,
            void (Checker::*each)(const json&, const std::string&) const) const {
    if (!root.contains(name)) return;
    const std::string p = std::string("/") + name;
    array(root[name], p);
    for (size_t i = 0; i < root[name].size(); ++i)
      (this->*each)(root[name][i], p + "/" + std::to_string(i));
  }

  void check_mesh(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key != "primitives") return;
      array(v, q);
      if (v.empty()) fail(q, "is empty; a mesh needs at least one primitive");
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string r = q + "/" + std::to_string(i);
        members(v[i], r, [&](const std::string& k, const json& w, const std::string& s) {
          if (k == "indices" || k == "material" || k == "mode") index(w, s);
          if (k == "attributes") {
            object(w, s);
            for (auto a = w.begin(); a != w.end(); ++a) index(a.value(), s + "/" + a.key());
          }
          if (k == "targets") array(w, s);
        });
        if (!v[i].contains("attributes")) fail(r, "has no attributes");
      }
    });
    if (!j.contains("primitives")) fail(p, "has no primitives");
  }

  void check_material(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "pbrMetallicRoughness") {
        members(v, q, [&](const std::string& k, const json& w, const std::string& s) {
          if (k == "baseColorFactor") numbers(w, s, 4);
          if (k == "metallicFactor" || k == "roughnessFactor") number(w, s);
          if (k == "baseColorTexture" || k == "metallicRoughnessTexture") texture_info(w, s);
        });
      }
      if (key == "normalTexture" || key == "occlusionTexture" || key == "emissiveTexture")
        texture_info(v, q);
      if (key == "emissiveFactor") numbers(v, q, 3);
      if (key == "alphaCutoff") number(v, q);
      if (key == "alphaMode") string(v, q);
      if (key == "doubleSided" && !v.is_boolean()) fail(q, "must be true or false");
    });
  }

  void check_node(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "mesh" || key == "camera" || key == "skin") index(v, q);
      if (key == "children") {
        array(v, q);
        for (size_t i = 0; i < v.size(); ++i) index(v[i], q + "/" + std::to_string(i));
      }
      if (key == "matrix") numbers(v, q, 16);
      if (key == "translation" || key == "scale") numbers(v, q, 3);
      if (key == "rotation") numbers(v, q, 4);
    });
  }

  void check_accessor(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "bufferView" || key == "byteOffset" || key == "componentType" || key == "count")
        index(v, q);
      if (key == "type") string(v, q);
      if (key == "sparse") object(v, q);
    });
    if (!j.contains("count") || !j.contains("componentType") || !j.contains("type")) {
      fail(p, "needs count, componentType and type");
    }
  }

  void check_buffer_view(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "buffer" || key == "byteOffset" || key == "byteLength" || key == "byteStride" ||
          key == "target")
        index(v, q);
    });
    if (!j.contains("buffer") || !j.contains("byteLength")) fail(p, "needs buffer and byteLength");
  }

  void check_buffer(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "byteLength") index(v, q);
      if (key == "uri") string(v, q);
    });
  }

  void check_texture(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "source" || key == "sampler") index(v, q);
    });
  }

  void check_image(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "uri" || key == "mimeType") string(v, q);
      if (key == "bufferView") index(v, q);
    });
  }

  void check_sampler(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "magFilter" || key == "minFilter" || key == "wrapS" || key == "wrapT") index(v, q);
    });
  }

  void check_scene(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key != "nodes") return;
      array(v, q);
      for (size_t i = 0; i < v.size(); ++i) index(v[i], q + "/" + std::to_string(i));
    });
  }

  void check_camera(const json& j, const std::string& p) const {
    members(j, p, [&](const std::string& key, const json& v, const std::string& q) {
      if (key == "type") string(v, q);
      if (key == "perspective" || key == "orthographic") object(v, q);
    });
  }

  void check_other(const json& j, const std::string& p) const { object(j, p); }

  // Every buffer view inside the declared length of its buffer, and every image's buffer view
  // real: tinygltf hands image bytes to the decoder without checking either.
  void check_views_fit(const json& root) const {
    const json empty = json::array();
    const json& buffers = root.contains("buffers") ? root["buffers"] : empty;
    const json& views = root.contains("bufferViews") ? root["bufferViews"] : empty;
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string p = "/bufferViews/" + std::to_string(i);
      const auto buffer = views[i]["buffer"].get<uint64_t>();
      if (buffer >= buffers.size()) fail(p + "/buffer", "refers to a buffer that does not exist");
      const uint64_t offset = views[i].value("byteOffset", uint64_t(0));
      const uint64_t length = views[i]["byteLength"].get<uint64_t>();
      const uint64_t buffer_length = buffers[buffer].value("byteLength", uint64_t(0));
      if (offset > buffer_length || length > buffer_length - offset) {
        fail(p, "runs past the end of buffer " + std::to_string(buffer) + " (" +
                    std::to_string(offset) + " + " + std::to_string(length) + " > " +
                    std::to_string(buffer_length) + " bytes)");
      }
    }
    if (!root.contains("images")) return;
    for (size_t i = 0; i < root["images"].size(); ++i) {
      const json& image = root["images"][i];
      if (image.contains("bufferView") && image["bufferView"].get<uint64_t>() >= views.size()) {
        fail("/images/" + std::to_string(i) + "/bufferView",
             "refers to a buffer view that does not exist");
      }
    }
  }

  void check(const json& root) const {
    object(root, "the top level");
    if (!root.contains("asset")) fail("/asset", "is missing (required by glTF 2.0)");
    object(root["asset"], "/asset");
    if (!root["asset"].contains("version") || !root["asset"]["version"].is_string())
      fail("/asset/version", "must be a string");
    const std::string version = root["asset"]["version"];
    if (version.rfind("2.", 0) != 0)
      fail("/asset/version", "is " + version + "; Versor reads glTF 2.x");
    if (root.contains("scene")) index(root["scene"], "/scene");
    for (const char* name : {"extensionsUsed", "extensionsRequired"}) {
      if (!root.contains(name)) continue;
      array(root[name], std::string("/") + name);
      for (size_t i = 0; i < root[name].size(); ++i)
        string(root[name][i], std::string("/") + name + "/" + std::to_string(i));
    }
    // A file whose required extensions Versor does not draw would be drawn wrong: refused.
    if (root.contains("extensionsRequired")) {
      for (const json& required : root["extensionsRequired"]) {
        const std::string extension = required;
        if (!gltf::drawn_extension(extension)) {
          throw Error(file_ + ": requires the extension " + extension +
                      ", which Versor does not draw. glTF 2.0 (section 3.12): \"All glTF " +
                      "extensions required to load and/or render an asset MUST be listed in the " +
                      "top-level extensionsRequired array\", so the file cannot be drawn right " +
                      "without it");
        }
      }
    }
    if (root.contains("extensions")) object(root["extensions"], "/extensions");
    list(root, "meshes", &Checker::check_mesh);
    list(root, "materials", &Checker::check_material);
    list(root, "nodes", &Checker::check_node);
    list(root, "accessors", &Checker::check_accessor);
    list(root, "bufferViews", &Checker::check_buffer_view);
    list(root, "buffers", &Checker::check_buffer);
    list(root, "textures", &Checker::check_texture);
    list(root, "images", &Checker::check_image);
    list(root, "samplers", &Checker::check_sampler);
    list(root, "scenes", &Checker::check_scene);
    list(root, "cameras", &Checker::check_camera);
    check_views_fit(root);
    list(root, "skins", &Checker::check_other);
    list(root, "animations", &Checker::check_other);
  }

 private:
  std::string file_;
};

// The whole file in one read (an istreambuf_iterator copy goes byte by byte: slow on big files).
std::vector<char> read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw Error(file.string() + ": cannot be read");
  std::vector<char> bytes(size_t(in.tellg()));
  in.seekg(0);
  in.read(bytes.data(), std::streamsize(bytes.size()));
  if (!in) throw Error(file.string() + ": cannot be read");
  return bytes;
}

uint32_t le32(const std::vector<char>& bytes, size_t at) {
  uint32_t v;
  std::memcpy(&v, bytes.data() + at, 4);
  return v;
}

}  // namespace

nlohmann::json check_structure(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::vector<char> bytes = read_bytes(file);
  std::string text;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
    if (bytes.size() < 20) throw Error(name + ": truncated GLB header");
    if (le32(bytes, 4) != 2)
      throw Error(name + ": GLB version " + std::to_string(le32(bytes, 4)) + ", expected 2");
    if (le32(bytes, 8) != bytes.size()) {
      throw Error(name + ": GLB header says " + std::to_string(le32(bytes, 8)) +
                  " bytes, the file has " + std::to_string(bytes.size()) +
                  " (truncated or padded)");
    }
    const uint32_t length = le32(bytes, 12);
    if (std::memcmp(bytes.data() + 16, "JSON", 4) != 0)
      throw Error(name + ": the first GLB chunk is not JSON");
    if (uint64_t(length) + 20 > bytes.size())
      throw Error(name + ": the GLB JSON chunk runs past the end of the file");
    text.assign(bytes.data() + 20, length);
  } else {
    text.assign(bytes.begin(), bytes.end());
  }
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {  // parse errors, and numbers out of range
    throw Error(name + ": not valid JSON (" + e.what() + ")");
  }
  Checker(name).check(root);
  return root;
}

std::vector<unsigned char> glb_with_json(const std::filesystem::path& file,
                                         const std::string& json) {
  const std::vector<char> bytes = read_bytes(file);
  // check_structure has checked the header and the JSON chunk's length.
  const size_t rest = 20 + size_t(le32(bytes, 12));
  std::string text = json;
  while (text.size() % 4 != 0) text += ' ';
  std::vector<unsigned char> out;
  const auto put32 = [&](uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
  };
  const uint64_t total = 20 + text.size() + (bytes.size() - std::min(rest, bytes.size()));
  if (total > UINT32_MAX) throw Error(file.string() + ": too large for a GLB container");
  out.insert(out.end(), {'g', 'l', 'T', 'F'});
  put32(2);
  put32(uint32_t(total));
  put32(uint32_t(text.size()));
  out.insert(out.end(), {'J', 'S', 'O', 'N'});
  out.insert(out.end(), text.begin(), text.end());
  if (rest < bytes.size()) out.insert(out.end(), bytes.begin() + ptrdiff_t(rest), bytes.end());
  return out;
}

}  // namespace versor::gltf
