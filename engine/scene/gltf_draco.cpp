#include "gltf_draco.h"

#include <draco/compression/decode.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

#include "gltf_accessors.h"
#include "versor/error.h"

namespace versor::gltf {

namespace {

constexpr const char* kExtension = "KHR_draco_mesh_compression";

// The decoded values' bounds, replacing the file's min / max where it has them (Draco's
// quantization moves values slightly, and a processed copy of the file must state true bounds).
template <class T>
void restate_bounds(tinygltf::Accessor& a, const std::vector<unsigned char>& bytes) {
  if (a.minValues.empty() && a.maxValues.empty()) return;
  const size_t components = a.count > 0 ? bytes.size() / sizeof(T) / a.count : 0;
  if (components == 0) return;
  a.minValues.assign(components, 0.0);
  a.maxValues.assign(components, 0.0);
  for (size_t e = 0; e < a.count; ++e) {
    for (size_t c = 0; c < components; ++c) {
      T v;
      std::memcpy(&v, bytes.data() + (e * components + c) * sizeof(T), sizeof(T));
      if (e == 0 || double(v) < a.minValues[c]) a.minValues[c] = double(v);
      if (e == 0 || double(v) > a.maxValues[c]) a.maxValues[c] = double(v);
    }
  }
}

// Appends `bytes` as a buffer with one view and points `accessor` at it.
void point_accessor_at(tinygltf::Model& model, int accessor, std::vector<unsigned char> bytes,
                       int component_type) {
  tinygltf::Accessor& target = model.accessors[size_t(accessor)];
  if (component_type == TINYGLTF_COMPONENT_TYPE_FLOAT) restate_bounds<float>(target, bytes);
  if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    restate_bounds<uint32_t>(target, bytes);
  if (component_type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
    restate_bounds<uint16_t>(target, bytes);
  tinygltf::Buffer buffer;
  buffer.name = "decoded Draco data";
  buffer.data = std::move(bytes);
  model.buffers.push_back(std::move(buffer));
  tinygltf::BufferView view;
  view.buffer = int(model.buffers.size() - 1);
  view.byteLength = model.buffers.back().data.size();
  model.bufferViews.push_back(view);
  tinygltf::Accessor& a = model.accessors[size_t(accessor)];
  a.bufferView = int(model.bufferViews.size() - 1);
  a.byteOffset = 0;
  a.componentType = component_type;
  a.normalized = false;
  a.sparse.isSparse = false;  // the decoded data is the whole attribute
}

template <class T>
std::vector<unsigned char> attribute_values(const draco::Mesh& mesh,
                                            const draco::PointAttribute& attribute, int components,
                                            const std::string& where) {
  std::vector<unsigned char> bytes(size_t(mesh.num_points()) * size_t(components) * sizeof(T));
  std::vector<T> value(static_cast<size_t>(components));
  for (uint32_t p = 0; p < mesh.num_points(); ++p) {
    const draco::AttributeValueIndex index = attribute.mapped_index(draco::PointIndex(p));
    if (index.value() >= attribute.size() ||
        !attribute.ConvertValue<T>(index, int8_t(components), value.data()))
      throw Error(where + ": point " + std::to_string(p) + " has no value");
    std::memcpy(bytes.data() + size_t(p) * size_t(components) * sizeof(T), value.data(),
                size_t(components) * sizeof(T));
  }
  return bytes;
}

void decode_primitive(tinygltf::Model& model, tinygltf::Primitive& primitive,
                      const std::string& where) {
  const tinygltf::Value& ext = primitive.extensions.at(kExtension);
  if (!ext.IsObject() || !ext.Has("bufferView") || !ext.Get("bufferView").IsInt() ||
      !ext.Has("attributes") || !ext.Get("attributes").IsObject())
    throw Error(where + ": " + kExtension + " needs a bufferView and an attributes object");
  const int view_index = ext.Get("bufferView").GetNumberAsInt();
  if (view_index < 0 || size_t(view_index) >= model.bufferViews.size())
    throw Error(where + ": Draco buffer view " + std::to_string(view_index) + " does not exist");
  const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size() ||
      uint64_t(view.byteOffset) + view.byteLength > model.buffers[size_t(view.buffer)].data.size())
    throw Error(where + ": Draco buffer view " + std::to_string(view_index) +
                " lies outside its buffer");
  draco::DecoderBuffer stream;
  stream.Init(reinterpret_cast<const char*>(model.buffers[size_t(view.buffer)].data.data() +
                                            view.byteOffset),
              view.byteLength);
  draco::Decoder decoder;
  auto decoded = decoder.DecodeMeshFromBuffer(&stream);
  if (!decoded.ok())
    throw Error(where + ": the Draco stream is damaged (" + decoded.status().error_msg_string() +
                ")");
  const std::unique_ptr<draco::Mesh> mesh = std::move(decoded).value();
  if (!mesh) throw Error(where + ": the Draco stream holds no mesh");

  if (primitive.indices >= 0) {
    if (size_t(primitive.indices) >= model.accessors.size())
      throw Error(where + ": indices accessor " + std::to_string(primitive.indices) +
                  " does not exist");
    const size_t count = size_t(mesh->num_faces()) * 3;
    if (model.accessors[size_t(primitive.indices)].count != count)
      throw Error(where + ": the indices accessor has " +
                  std::to_string(model.accessors[size_t(primitive.indices)].count) +
                  " elements, the Draco stream " + std::to_string(count));
    std::vector<unsigned char> bytes(count * 4);
    for (uint32_t f = 0; f < mesh->num_faces(); ++f) {
      const auto& face = mesh->face(draco::FaceIndex(f));
      for (int k = 0; k < 3; ++k) {
        const uint32_t index = face[size_t(k)].value();
        std::memcpy(bytes.data() + (size_t(f) * 3 + size_t(k)) * 4, &index, 4);
      }
    }
    point_accessor_at(model, primitive.indices, std::move(bytes),
                      TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT);
  }

  const tinygltf::Value& attributes = ext.Get("attributes");
  for (const std::string& name : attributes.Keys()) {
    const std::string at = where + " " + name;
    const auto found = primitive.attributes.find(name);
    if (found == primitive.attributes.end())
      throw Error(at + ": compressed by Draco but not an attribute of the primitive");
    const int accessor = found->second;
    if (accessor < 0 || size_t(accessor) >= model.accessors.size())
      throw Error(at + ": accessor " + std::to_string(accessor) + " does not exist");
    if (!attributes.Get(name).IsInt() || attributes.Get(name).GetNumberAsInt() < 0)
      throw Error(at + ": the Draco attribute id must be a non-negative integer");
    const draco::PointAttribute* attribute =
        mesh->GetAttributeByUniqueId(uint32_t(attributes.Get(name).GetNumberAsInt()));
    if (!attribute)
      throw Error(at + ": the Draco stream has no attribute " +
                  std::to_string(attributes.Get(name).GetNumberAsInt()));
    const tinygltf::Accessor& a = model.accessors[size_t(accessor)];
    const int components = accessor_type(a.type).components;
    if (components == 0 || components > 4)
      throw Error(at + ": the accessor's type cannot hold a Draco attribute");
    if (a.count != mesh->num_points())
      throw Error(at + ": the accessor has " + std::to_string(a.count) +
                  " elements, the Draco stream " + std::to_string(mesh->num_points()) + " points");
    if (name.rfind("JOINTS_", 0) == 0) {
      point_accessor_at(model, accessor,
                        attribute_values<uint16_t>(*mesh, *attribute, components, at),
                        TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT);
    } else {
      point_accessor_at(model, accessor, attribute_values<float>(*mesh, *attribute, components, at),
                        TINYGLTF_COMPONENT_TYPE_FLOAT);
    }
  }
}

}  // namespace

bool stand_in_draco_index_views(nlohmann::json& root) {
  if (!root.contains("meshes") || !root["meshes"].is_array() || !root.contains("accessors") ||
      !root["accessors"].is_array())
    return false;
  nlohmann::json& accessors = root["accessors"];
  bool changed = false;
  for (const nlohmann::json& mesh : root["meshes"]) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array())
      continue;
    for (const nlohmann::json& p : mesh["primitives"]) {
      if (!p.is_object() || !p.contains("indices") || !p["indices"].is_number_unsigned() ||
          !p.contains("extensions") || !p["extensions"].is_object() ||
          !p["extensions"].contains(kExtension))
        continue;
      const nlohmann::json& ext = p["extensions"][kExtension];
      const size_t indices = p["indices"].get<size_t>();
      if (!ext.is_object() || !ext.contains("bufferView") ||
          !ext["bufferView"].is_number_unsigned() || indices >= accessors.size() ||
          !accessors[indices].is_object() || accessors[indices].contains("bufferView"))
        continue;
      // Any existing view will do (an invalid Draco view is reported when decoding).
      const bool valid = root.contains("bufferViews") && root["bufferViews"].is_array() &&
                         ext["bufferView"].get<size_t>() < root["bufferViews"].size();
      accessors[indices]["bufferView"] = valid ? ext["bufferView"].get<size_t>() : 0;
      changed = true;
    }
  }
  return changed;
}

void decode_draco_primitives(tinygltf::Model& model, const std::string& file) {
  for (size_t m = 0; m < model.meshes.size(); ++m) {
    tinygltf::Mesh& mesh = model.meshes[m];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      tinygltf::Primitive& primitive = mesh.primitives[p];
      if (!primitive.extensions.count(kExtension)) continue;
      const std::string where = file + ": mesh '" +
                                (mesh.name.empty() ? std::to_string(m) : mesh.name) +
                                "' primitive " + std::to_string(p);
      decode_primitive(model, primitive, where);
      primitive.extensions.erase(kExtension);
    }
  }
  for (auto* list : {&model.extensionsUsed, &model.extensionsRequired})
    std::erase(*list, std::string(kExtension));
}

}  // namespace versor::gltf
