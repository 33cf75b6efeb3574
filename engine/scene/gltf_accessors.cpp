#include "gltf_accessors.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "versor/error.h"

namespace versor::gltf {

namespace {

int component_size(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;
    default:
      return 0;
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type";
  }
}

// Each element's components as doubles, normalized integers mapped to [0, 1].
struct Elements {
  size_t count = 0;
  int components = 0;
  std::vector<double> values;
  double at(size_t element, int component) const {
    return values[element * size_t(components) + component];
  }
};

Elements read(const tinygltf::Model& model, int index, const std::string& what, int expected_type,
              std::initializer_list<int> allowed_components, bool allow_normalized_ints) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    throw Error(what + ": accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& a = model.accessors[index];
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  if (a.type != expected_type) {
    throw Error(where + " is " + type_name(a.type) + ", expected " + type_name(expected_type));
  }
  bool allowed = false;
  for (int c : allowed_components) allowed = allowed || c == a.componentType;
  if (!allowed)
    throw Error(where + " has unsupported component type " + std::to_string(a.componentType));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && allow_normalized_ints && !a.normalized) {
    throw Error(where + " has integer components that are not normalized");
  }
  if (a.sparse.isSparse) throw Error(where + " is sparse, which Versor does not support");
  if (a.normalized &&
      (!allow_normalized_ints || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    throw Error(where + " is marked normalized, which glTF does not allow here");
  }
  Elements out;
  out.count = a.count;
  out.components = component_count(a.type);
  const size_t element_size = size_t(component_size(a.componentType)) * out.components;
  if (a.bufferView < 0) {
    // glTF: an accessor without a buffer view is all zeros. With no data to bound the count, a
    // file could ask for any amount of memory: it may hold no more than the file's buffers do,
    // or 1 MiB where they hold less.
    uint64_t file_bytes = 0;
    for (const tinygltf::Buffer& b : model.buffers) file_bytes += b.data.size();
    const uint64_t limit = std::max<uint64_t>(file_bytes, uint64_t(1) << 20);
    if (a.count > limit / std::max<size_t>(element_size, 1)) {
      throw Error(where + " claims " + std::to_string(a.count) + " elements (" +
                  std::to_string(uint64_t(a.count) * element_size) +
                  " bytes) without any data, more than the file's " + std::to_string(limit) +
                  "-byte limit");
    }
    out.values.assign(a.count * size_t(out.components), 0.0);
    return out;
  }
  if (a.count > (size_t(1) << 31)) {  // keeps the byte arithmetic below far from overflow
    throw Error(where + " claims " + std::to_string(a.count) + " elements");
  }
  if (size_t(a.bufferView) >= model.bufferViews.size()) {
    throw Error(where + " refers to buffer view " + std::to_string(a.bufferView) +
                ", which does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
    throw Error(where + ": buffer view " + std::to_string(a.bufferView) +
                " refers to a missing buffer");
  }
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  const size_t stride = view.byteStride ? view.byteStride : element_size;
  if (stride < element_size)
    throw Error(where + ": byte stride " + std::to_string(stride) + " is smaller than an element");
  const uint64_t view_end = uint64_t(view.byteOffset) + view.byteLength;
  if (view_end > data.size()) {
    throw Error(where + ": buffer view " + std::to_string(a.bufferView) + " ends at byte " +
                std::to_string(view_end) + " of a " + std::to_string(data.size()) + "-byte buffer");
  }
  if (a.count > 0) {
    const uint64_t last =
        uint64_t(view.byteOffset) + a.byteOffset + uint64_t(stride) * (a.count - 1) + element_size;
    if (last > view_end) {
      throw Error(where + ": " + std::to_string(a.count) +
                  " elements run past the end of buffer view " + std::to_string(a.bufferView));
    }
  }
  out.values.assign(a.count * size_t(out.components), 0.0);  // bounded by the checks above
  const unsigned char* base = data.data() + view.byteOffset + a.byteOffset;
  for (size_t e = 0; e < a.count; ++e) {
    const unsigned char* p = base + e * stride;
    for (int c = 0; c < out.components; ++c) {
      double v = 0.0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: {
          float f;
          std::memcpy(&f, p + 4 * c, 4);
          v = f;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          v = p[c];
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          uint16_t u;
          std::memcpy(&u, p + 2 * c, 2);
          v = u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
          uint32_t u;
          std::memcpy(&u, p + 4 * c, 4);
          v = u;
          break;
        }
        default:
          break;
      }
      if (a.normalized) {
        v /= a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ? 255.0 : 65535.0;
      }
      out.values[e * out.components + c] = v;
    }
  }
  return out;
}

void require_finite(const Elements& e, const std::string& what) {
  for (size_t i = 0; i < e.values.size(); ++i) {
    if (!std::isfinite(e.values[i])) {
      throw Error(what + ": element " + std::to_string(i / size_t(e.components)) +
                  " is not finite");
    }
  }
}

}  // namespace

std::vector<vec3> read_vec3(const tinygltf::Model& model, int accessor, const std::string& what) {
  const Elements e =
      read(model, accessor, what, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
  require_finite(e, what);
  std::vector<vec3> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = vec3(e.at(i, 0), e.at(i, 1), e.at(i, 2));
  return out;
}

std::vector<vec4> read_vec4(const tinygltf::Model& model, int accessor, const std::string& what) {
  const Elements e =
      read(model, accessor, what, TINYGLTF_TYPE_VEC4, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
  require_finite(e, what);
  std::vector<vec4> out(e.count);
  for (size_t i = 0; i < e.count; ++i)
    out[i] = vec4(e.at(i, 0), e.at(i, 1), e.at(i, 2), e.at(i, 3));
  return out;
}

std::vector<vec2> read_uv(const tinygltf::Model& model, int accessor, const std::string& what) {
  const Elements e = read(model, accessor, what, TINYGLTF_TYPE_VEC2,
                          {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                          true);
  require_finite(e, what);
  std::vector<vec2> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = vec2(e.at(i, 0), e.at(i, 1));
  return out;
}

std::vector<vec4> read_color(const tinygltf::Model& model, int accessor, const std::string& what) {
  const bool rgb = accessor >= 0 && size_t(accessor) < model.accessors.size() &&
                   model.accessors[size_t(accessor)].type == TINYGLTF_TYPE_VEC3;
  const Elements e = read(model, accessor, what, rgb ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4,
                          {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                          true);
  require_finite(e, what);
  std::vector<vec4> out(e.count);
  for (size_t i = 0; i < e.count; ++i)
    out[i] = vec4(e.at(i, 0), e.at(i, 1), e.at(i, 2), rgb ? 1.0f : e.at(i, 3));
  return out;
}

std::vector<vec4> read_weights(const tinygltf::Model& model, int accessor,
                               const std::string& what) {
  const Elements e = read(model, accessor, what, TINYGLTF_TYPE_VEC4,
                          {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                          true);
  require_finite(e, what);
  std::vector<vec4> out(e.count);
  for (size_t i = 0; i < e.count; ++i)
    out[i] = vec4(e.at(i, 0), e.at(i, 1), e.at(i, 2), e.at(i, 3));
  return out;
}

std::vector<u16vec4> read_joints(const tinygltf::Model& model, int accessor,
                                 const std::string& what) {
  const Elements e =
      read(model, accessor, what, TINYGLTF_TYPE_VEC4,
           {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}, false);
  std::vector<u16vec4> out(e.count);
  for (size_t i = 0; i < e.count; ++i) {
    out[i] = u16vec4(uint16_t(e.at(i, 0)), uint16_t(e.at(i, 1)), uint16_t(e.at(i, 2)),
                     uint16_t(e.at(i, 3)));
  }
  return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, int accessor,
                                   const std::string& what) {
  const Elements e =
      read(model, accessor, what, TINYGLTF_TYPE_SCALAR,
           {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
            TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
           false);
  std::vector<uint32_t> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = uint32_t(e.values[i]);
  return out;
}

std::vector<glm::mat4> read_mat4(const tinygltf::Model& model, int accessor,
                                 const std::string& what) {
  const Elements e =
      read(model, accessor, what, TINYGLTF_TYPE_MAT4, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
  require_finite(e, what);
  std::vector<glm::mat4> out(e.count);
  for (size_t i = 0; i < e.count; ++i) {
    for (int c = 0; c < 16; ++c) out[i][c / 4][c % 4] = float(e.at(i, c));
  }
  return out;
}

std::vector<float> read_scalars(const tinygltf::Model& model, int accessor,
                                const std::string& what) {
  const Elements e =
      read(model, accessor, what, TINYGLTF_TYPE_SCALAR, {TINYGLTF_COMPONENT_TYPE_FLOAT}, false);
  require_finite(e, what);
  std::vector<float> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = float(e.values[i]);
  return out;
}

}  // namespace versor::gltf
