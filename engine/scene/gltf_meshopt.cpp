#include "gltf_meshopt.h"

#include <meshoptimizer.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "versor/error.h"

namespace versor::gltf {

namespace {

constexpr const char* kExtensions[] = {"EXT_meshopt_compression", "KHR_meshopt_compression"};

// meshoptimizer's vertex codec spends at least 2 header bits per 16 bytes it produces (a ratio
// of 64), its index codecs at least 4 bits per triangle or 8 per index: a stream that claims more
// than 256 times its own size (plus a margin for tiny streams) is damaged, and refusing it keeps
// a few bytes of file from asking for gigabytes of memory.
constexpr uint64_t kMaxExpansion = 256;
constexpr uint64_t kExpansionMargin = uint64_t(1) << 20;

struct Compressed {
  const char* extension = nullptr;
  int buffer = -1;
  uint64_t offset = 0, length = 0, stride = 0, count = 0;
  std::string mode, filter;
};

uint64_t unsigned_member(const tinygltf::Value& v, const char* key, bool required,
                         const std::string& where) {
  if (!v.Has(key)) {
    if (required) throw Error(where + " has no " + key);
    return 0;
  }
  const tinygltf::Value& m = v.Get(key);
  if (!m.IsNumber() || m.GetNumberAsDouble() < 0 || m.GetNumberAsDouble() > 9.0e15 ||
      m.GetNumberAsDouble() != double(uint64_t(m.GetNumberAsDouble())))
    throw Error(where + ": " + key + " must be a non-negative integer");
  return uint64_t(m.GetNumberAsDouble());
}

std::string string_member(const tinygltf::Value& v, const char* key, const char* fallback,
                          const std::string& where) {
  if (!v.Has(key)) return fallback;
  if (!v.Get(key).IsString()) throw Error(where + ": " + key + " must be a string");
  return v.Get(key).Get<std::string>();
}

Compressed compressed_of(const tinygltf::Value& ext, const char* name, const std::string& where) {
  if (!ext.IsObject()) throw Error(where + " is not an object");
  Compressed c;
  c.extension = name;
  c.buffer = int(unsigned_member(ext, "buffer", true, where));
  c.offset = unsigned_member(ext, "byteOffset", false, where);
  c.length = unsigned_member(ext, "byteLength", true, where);
  c.stride = unsigned_member(ext, "byteStride", true, where);
  c.count = unsigned_member(ext, "count", true, where);
  c.mode = string_member(ext, "mode", "", where);
  c.filter = string_member(ext, "filter", "NONE", where);
  return c;
}

void check_stride(const Compressed& c, const std::string& where) {
  if (c.mode == "ATTRIBUTES") {
    if (c.stride == 0 || c.stride > 256 || c.stride % 4 != 0)
      throw Error(where + ": byteStride " + std::to_string(c.stride) +
                  " is not a multiple of 4 between 4 and 256, as mode ATTRIBUTES requires");
    return;
  }
  if (c.mode != "TRIANGLES" && c.mode != "INDICES")
    throw Error(where + ": mode '" + c.mode + "' is not ATTRIBUTES, TRIANGLES or INDICES");
  if (c.stride != 2 && c.stride != 4)
    throw Error(where + ": byteStride " + std::to_string(c.stride) + " is not 2 or 4, as mode " +
                c.mode + " requires");
  if (c.mode == "TRIANGLES" && c.count % 3 != 0)
    throw Error(where + ": count " + std::to_string(c.count) +
                " is not a whole number of triangles");
  if (c.filter != "NONE")
    throw Error(where + ": filter " + c.filter + " applies to mode ATTRIBUTES only");
}

// Each filter's stride rule, checked before decoding so that the message names the real problem.
void check_filter(const Compressed& c, const std::string& where) {
  if (c.filter == "NONE" || c.filter == "EXPONENTIAL") return;
  if (c.filter == "OCTAHEDRAL") {
    if (c.stride != 4 && c.stride != 8)
      throw Error(where + ": filter OCTAHEDRAL needs byteStride 4 or 8, not " +
                  std::to_string(c.stride));
  } else if (c.filter == "QUATERNION") {
    if (c.stride != 8)
      throw Error(where + ": filter QUATERNION needs byteStride 8, not " +
                  std::to_string(c.stride));
  } else if (c.filter == "COLOR") {
    throw Error(where + ": filter COLOR (KHR_meshopt_compression) needs meshoptimizer 0.25 or " +
                "newer; Versor is built with meshoptimizer " +
                std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." +
                std::to_string(MESHOPTIMIZER_VERSION % 1000 / 10));
  } else {
    throw Error(where + ": filter '" + c.filter +
                "' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
  }
}

// The filters undo what the encoder did to the decoded bytes (octahedral normals, quaternions
// with the largest component dropped, floats with a shared exponent), in place.
// (check_filter has checked the strides.)
void apply_filter(const Compressed& c, std::vector<unsigned char>& bytes) {
  if (c.filter == "OCTAHEDRAL")
    meshopt_decodeFilterOct(bytes.data(), size_t(c.count), size_t(c.stride));
  else if (c.filter == "QUATERNION")
    meshopt_decodeFilterQuat(bytes.data(), size_t(c.count), size_t(c.stride));
  else if (c.filter == "EXPONENTIAL")
    meshopt_decodeFilterExp(bytes.data(), size_t(c.count), size_t(c.stride));
}

std::vector<unsigned char> decode(const tinygltf::Model& model, const Compressed& c,
                                  const std::string& where) {
  if (c.buffer < 0 || size_t(c.buffer) >= model.buffers.size())
    throw Error(where + " refers to buffer " + std::to_string(c.buffer) + ", which does not exist");
  const std::vector<unsigned char>& source = model.buffers[size_t(c.buffer)].data;
  if (c.offset + c.length > source.size() || c.offset > source.size())
    throw Error(where + ": bytes " + std::to_string(c.offset) + " to " +
                std::to_string(c.offset + c.length) + " lie outside buffer " +
                std::to_string(c.buffer) + " (" + std::to_string(source.size()) + " bytes)");
  check_stride(c, where);
  check_filter(c, where);
  if (c.count > (uint64_t(1) << 32) ||
      c.count * c.stride > c.length * kMaxExpansion + kExpansionMargin)
    throw Error(where + ": " + std::to_string(c.count) + " elements of " +
                std::to_string(c.stride) + " bytes cannot come from a " + std::to_string(c.length) +
                "-byte stream (the stream is damaged)");
  const unsigned char* stream = source.data() + c.offset;
  std::vector<unsigned char> out(size_t(c.count * c.stride));
  int result = 0;
  if (c.mode == "ATTRIBUTES") {
    // Version 1 of the vertex codec (allowed by KHR_meshopt_compression) is newer than the
    // meshoptimizer Versor is built with: say so rather than call the stream damaged.
    if (c.length > 0 && (stream[0] & 0xf0) == 0xa0 && (stream[0] & 0x0f) > 0)
      throw Error(where + ": vertex stream version " + std::to_string(stream[0] & 0x0f) +
                  " needs a newer meshoptimizer than " +
                  std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." +
                  std::to_string(MESHOPTIMIZER_VERSION % 1000 / 10) +
                  ", which Versor is built with (it decodes version 0)");
    result = meshopt_decodeVertexBuffer(out.data(), size_t(c.count), size_t(c.stride), stream,
                                        size_t(c.length));
  } else if (c.mode == "TRIANGLES") {
    result = meshopt_decodeIndexBuffer(out.data(), size_t(c.count), size_t(c.stride), stream,
                                       size_t(c.length));
  } else {
    result = meshopt_decodeIndexSequence(out.data(), size_t(c.count), size_t(c.stride), stream,
                                         size_t(c.length));
  }
  if (result != 0)
    throw Error(where + ": the " + c.mode + " stream is damaged (meshoptimizer error " +
                std::to_string(result) + ")");
  apply_filter(c, out);
  return out;
}

}  // namespace

bool stand_in_fallback_buffers(nlohmann::json& root) {
  if (!root.contains("buffers") || !root["buffers"].is_array()) return false;
  bool changed = false;
  for (nlohmann::json& buffer : root["buffers"]) {
    if (!buffer.is_object() || buffer.contains("uri") || !buffer.contains("extensions")) continue;
    const nlohmann::json& extensions = buffer["extensions"];
    if (!extensions.is_object()) continue;
    for (const char* name : kExtensions) {
      if (!extensions.contains(name) || !extensions[name].is_object()) continue;
      const nlohmann::json& ext = extensions[name];
      if (ext.contains("fallback") && ext["fallback"] == true) {
        buffer["uri"] = "data:application/octet-stream;base64,AAAAAA==";
        buffer["byteLength"] = 4;
        changed = true;
      }
    }
  }
  return changed;
}

void decode_meshopt_buffer_views(tinygltf::Model& model, const std::string& file) {
  for (size_t v = 0; v < model.bufferViews.size(); ++v) {
    tinygltf::BufferView& view = model.bufferViews[v];
    for (const char* name : kExtensions) {
      const auto ext = view.extensions.find(name);
      if (ext == view.extensions.end()) continue;
      const std::string where = file + ": buffer view " + std::to_string(v) + " (" + name + ")";
      const Compressed c = compressed_of(ext->second, name, where);
      std::vector<unsigned char> bytes = decode(model, c, where);
      if (bytes.size() > view.byteLength)
        throw Error(where + " decodes to " + std::to_string(bytes.size()) +
                    " bytes, more than the view's byteLength " + std::to_string(view.byteLength));
      bytes.resize(view.byteLength, 0);
      tinygltf::Buffer decoded;
      decoded.name = "decoded buffer view " + std::to_string(v);
      decoded.data = std::move(bytes);
      model.buffers.push_back(std::move(decoded));
      view.buffer = int(model.buffers.size() - 1);
      view.byteOffset = 0;
      if (c.mode == "ATTRIBUTES") view.byteStride = size_t(c.stride);
      view.extensions.erase(ext);
      break;
    }
  }
  // A view left in a fallback buffer would read the 4-byte stand-in.
  for (size_t v = 0; v < model.bufferViews.size(); ++v) {
    const int b = model.bufferViews[v].buffer;
    if (b < 0 || size_t(b) >= model.buffers.size()) continue;  // reported by the accessor reader
    for (const char* name : kExtensions) {
      if (model.buffers[size_t(b)].extensions.count(name) &&
          model.buffers[size_t(b)].uri.rfind("data:", 0) == 0)
        throw Error(file + ": buffer view " + std::to_string(v) + " lies in buffer " +
                    std::to_string(b) + ", a " + name +
                    " fallback buffer that holds no data, but the view is not compressed");
    }
  }
  // The model now holds plain data: it no longer uses the extension (a processed copy written
  // from it must not claim to).
  for (const char* name : kExtensions) {
    for (tinygltf::Buffer& buffer : model.buffers) buffer.extensions.erase(name);
    for (auto* list : {&model.extensionsUsed, &model.extensionsRequired})
      std::erase(*list, std::string(name));
  }
}

}  // namespace versor::gltf
