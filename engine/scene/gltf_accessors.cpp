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

// Which integer encodings an accessor may use besides FLOAT: glTF core, widened by
// KHR_mesh_quantization for POSITION, NORMAL, TANGENT, TEXCOORD_n and morph target deltas.
enum class Ints { plain, normalized, any };  // plain: never normalized

struct Format {
  int type;
  std::initializer_list<int> component_types;
  Ints ints;
};

constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;
constexpr int kByte = TINYGLTF_COMPONENT_TYPE_BYTE;
constexpr int kUnsignedByte = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
constexpr int kShort = TINYGLTF_COMPONENT_TYPE_SHORT;
constexpr int kUnsignedShort = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
constexpr int kUnsignedInt = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;

// Each element's components as doubles, normalized integers mapped to [0, 1] or [-1, 1].
struct Elements {
  size_t count = 0;
  int components = 0;
  std::vector<double> values;
  double at(size_t element, int component) const {
    return values[element * size_t(components) + component];
  }
};

// glTF 2.0 section 3.11 (animation) and KHR_mesh_quantization: signed values map to [-1, 1]
// with the most negative integer clamped, as the GPU does.
double component(const unsigned char* p, int component_type, bool normalized) {
  switch (component_type) {
    case kFloat: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case kByte: {
      const double v = double(int8_t(p[0]));
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case kUnsignedByte:
      return normalized ? p[0] / 255.0 : double(p[0]);
    case kShort: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : double(v);
    }
    case kUnsignedShort: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : double(v);
    }
    case kUnsignedInt: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return double(v);
    }
    default:
      return 0.0;
  }
}

// `count` elements of `components` components from a buffer view, starting `offset` bytes in,
// every byte bounds-checked; written to out[first_value...] in element order.
void read_view(const tinygltf::Model& model, int view_index, size_t offset, size_t count,
               int component_type, int components, bool normalized, bool strided,
               const std::string& where, double* out) {
  const size_t element_size = size_t(component_size(component_type)) * size_t(components);
  if (view_index < 0 || size_t(view_index) >= model.bufferViews.size()) {
    throw Error(where + " refers to buffer view " + std::to_string(view_index) +
                ", which does not exist");
  }
  const tinygltf::BufferView& view = model.bufferViews[size_t(view_index)];
  if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size()) {
    throw Error(where + ": buffer view " + std::to_string(view_index) +
                " refers to a missing buffer");
  }
  const std::vector<unsigned char>& data = model.buffers[size_t(view.buffer)].data;
  const size_t stride = strided && view.byteStride ? view.byteStride : element_size;
  if (stride < element_size)
    throw Error(where + ": byte stride " + std::to_string(stride) + " is smaller than an element");
  const uint64_t view_end = uint64_t(view.byteOffset) + view.byteLength;
  if (view_end > data.size()) {
    throw Error(where + ": buffer view " + std::to_string(view_index) + " ends at byte " +
                std::to_string(view_end) + " of a " + std::to_string(data.size()) + "-byte buffer");
  }
  if (count == 0) return;
  const uint64_t last =
      uint64_t(view.byteOffset) + offset + uint64_t(stride) * (count - 1) + element_size;
  if (last > view_end) {
    throw Error(where + ": " + std::to_string(count) +
                " elements run past the end of buffer view " + std::to_string(view_index));
  }
  const int size = component_size(component_type);
  const unsigned char* base = data.data() + view.byteOffset + offset;
  for (size_t e = 0; e < count; ++e) {
    const unsigned char* p = base + e * stride;
    for (int c = 0; c < components; ++c)
      out[e * size_t(components) + size_t(c)] = component(p + c * size, component_type, normalized);
  }
}

// glTF 2.0 section 3.6.2.3: a sparse accessor is its base (its buffer view, or zeros) with the
// listed elements replaced; the indices must be increasing and inside the accessor.
void apply_sparse(const tinygltf::Model& model, const tinygltf::Accessor& a,
                  const std::string& where, Elements& out) {
  const auto& sparse = a.sparse;
  if (sparse.count < 1 || size_t(sparse.count) > a.count) {
    throw Error(where + ": sparse count " + std::to_string(sparse.count) +
                " is not between 1 and the accessor's " + std::to_string(a.count) + " elements");
  }
  const int index_type = sparse.indices.componentType;
  if (index_type != kUnsignedByte && index_type != kUnsignedShort && index_type != kUnsignedInt) {
    throw Error(where + ": sparse indices have component type " + std::to_string(index_type) +
                ", expected UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT");
  }
  if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
    throw Error(where + ": sparse byte offsets must not be negative");
  const size_t count = size_t(sparse.count);
  std::vector<double> indices(count);
  read_view(model, sparse.indices.bufferView, size_t(sparse.indices.byteOffset), count, index_type,
            1, false, false, where + " sparse indices", indices.data());
  std::vector<double> values(count * size_t(out.components));
  read_view(model, sparse.values.bufferView, size_t(sparse.values.byteOffset), count,
            a.componentType, out.components, a.normalized, false, where + " sparse values",
            values.data());
  for (size_t i = 0; i < count; ++i) {
    if (indices[i] >= double(a.count)) {
      throw Error(where + ": sparse index " + std::to_string(uint64_t(indices[i])) +
                  " is past the accessor's " + std::to_string(a.count) + " elements");
    }
    if (i > 0 && !(indices[i] > indices[i - 1]))
      throw Error(where + ": sparse indices are not strictly increasing (at entry " +
                  std::to_string(i) + ")");
    std::copy_n(values.begin() + ptrdiff_t(i * size_t(out.components)), out.components,
                out.values.begin() + ptrdiff_t(size_t(indices[i]) * size_t(out.components)));
  }
}

Elements read(const tinygltf::Model& model, int index, const std::string& what,
              const Format& format) {
  if (index < 0 || size_t(index) >= model.accessors.size()) {
    throw Error(what + ": accessor " + std::to_string(index) + " does not exist");
  }
  const tinygltf::Accessor& a = model.accessors[index];
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  if (a.type != format.type) {
    throw Error(where + " is " + accessor_type(a.type).name + ", expected " +
                accessor_type(format.type).name);
  }
  bool allowed = false;
  for (int c : format.component_types) allowed = allowed || c == a.componentType;
  if (!allowed)
    throw Error(where + " has unsupported component type " + std::to_string(a.componentType));
  if (a.componentType != kFloat && format.ints == Ints::normalized && !a.normalized) {
    throw Error(where + " has integer components that are not normalized");
  }
  if (a.normalized && (format.ints == Ints::plain || a.componentType == kUnsignedInt ||
                       a.componentType == kFloat)) {
    throw Error(where + " is marked normalized, which glTF does not allow here");
  }
  Elements out;
  out.count = a.count;
  out.components = accessor_type(a.type).components;
  const size_t element_size = size_t(component_size(a.componentType)) * out.components;
  if (a.bufferView < 0) {
    // glTF: an accessor without a buffer view is all zeros (before any sparse replacement).
    // With no data to bound the count, a file could ask for any amount of memory: it may hold
    // no more than the file's buffers do, or 1 MiB where they hold less.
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
  } else {
    if (a.count > (size_t(1) << 31)) {  // keeps the byte arithmetic far from overflow
      throw Error(where + " claims " + std::to_string(a.count) + " elements");
    }
    // Bounded by the buffer: read_view checks the elements fit before anything is read, but
    // the allocation comes first, so the count is checked against the view's bytes here.
    if (size_t(a.bufferView) < model.bufferViews.size() &&
        a.count >
            model.bufferViews[size_t(a.bufferView)].byteLength / std::max<size_t>(element_size, 1) +
                1) {
      throw Error(where + ": " + std::to_string(a.count) +
                  " elements run past the end of buffer view " + std::to_string(a.bufferView));
    }
    out.values.assign(a.count * size_t(out.components), 0.0);
    read_view(model, a.bufferView, a.byteOffset, a.count, a.componentType, out.components,
              a.normalized, true, where, out.values.data());
  }
  if (a.sparse.isSparse) apply_sparse(model, a, where, out);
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

AccessorType accessor_type(int type) {
  static constexpr AccessorType kTypes[] = {
      {TINYGLTF_TYPE_SCALAR, 1, "SCALAR"}, {TINYGLTF_TYPE_VEC2, 2, "VEC2"},
      {TINYGLTF_TYPE_VEC3, 3, "VEC3"},     {TINYGLTF_TYPE_VEC4, 4, "VEC4"},
      {TINYGLTF_TYPE_MAT2, 4, "MAT2"},     {TINYGLTF_TYPE_MAT3, 9, "MAT3"},
      {TINYGLTF_TYPE_MAT4, 16, "MAT4"}};
  for (const AccessorType& t : kTypes)
    if (t.type == type) return t;
  return {type, 0, "an unknown type"};
}

namespace {

std::vector<vec2> as_vec2(const Elements& e) {
  std::vector<vec2> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = vec2(e.at(i, 0), e.at(i, 1));
  return out;
}
std::vector<vec3> as_vec3(const Elements& e) {
  std::vector<vec3> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = vec3(e.at(i, 0), e.at(i, 1), e.at(i, 2));
  return out;
}
std::vector<vec4> as_vec4(const Elements& e) {
  std::vector<vec4> out(e.count);
  for (size_t i = 0; i < e.count; ++i)
    out[i] = vec4(e.at(i, 0), e.at(i, 1), e.at(i, 2), e.at(i, 3));
  return out;
}

Elements read_finite(const tinygltf::Model& model, int accessor, const std::string& what,
                     const Format& format) {
  Elements e = read(model, accessor, what, format);
  require_finite(e, what);
  return e;
}

}  // namespace

std::vector<vec3> read_vec3(const tinygltf::Model& model, int accessor, const std::string& what) {
  return as_vec3(read_finite(model, accessor, what, {TINYGLTF_TYPE_VEC3, {kFloat}, Ints::plain}));
}

std::vector<vec4> read_vec4(const tinygltf::Model& model, int accessor, const std::string& what) {
  return as_vec4(read_finite(model, accessor, what, {TINYGLTF_TYPE_VEC4, {kFloat}, Ints::plain}));
}

std::vector<vec3> read_positions(const tinygltf::Model& model, int accessor,
                                 const std::string& what) {
  return as_vec3(read_finite(
      model, accessor, what,
      {TINYGLTF_TYPE_VEC3, {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort}, Ints::any}));
}

std::vector<vec3> read_position_deltas(const tinygltf::Model& model, int accessor,
                                       const std::string& what) {
  return as_vec3(
      read_finite(model, accessor, what, {TINYGLTF_TYPE_VEC3, {kFloat, kByte, kShort}, Ints::any}));
}

std::vector<vec3> read_directions(const tinygltf::Model& model, int accessor,
                                  const std::string& what) {
  return as_vec3(read_finite(model, accessor, what,
                             {TINYGLTF_TYPE_VEC3, {kFloat, kByte, kShort}, Ints::normalized}));
}

std::vector<vec4> read_tangents(const tinygltf::Model& model, int accessor,
                                const std::string& what) {
  return as_vec4(read_finite(model, accessor, what,
                             {TINYGLTF_TYPE_VEC4, {kFloat, kByte, kShort}, Ints::normalized}));
}

std::vector<vec4> read_rotations(const tinygltf::Model& model, int accessor,
                                 const std::string& what) {
  return as_vec4(read_finite(model, accessor, what,
                             {TINYGLTF_TYPE_VEC4,
                              {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort},
                              Ints::normalized}));
}

std::vector<float> read_weight_keys(const tinygltf::Model& model, int accessor,
                                    const std::string& what) {
  const Elements e = read_finite(model, accessor, what,
                                 {TINYGLTF_TYPE_SCALAR,
                                  {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort},
                                  Ints::normalized});
  return std::vector<float>(e.values.begin(), e.values.end());
}

std::vector<vec2> read_uv(const tinygltf::Model& model, int accessor, const std::string& what) {
  return as_vec2(read_finite(
      model, accessor, what,
      {TINYGLTF_TYPE_VEC2, {kFloat, kByte, kUnsignedByte, kShort, kUnsignedShort}, Ints::any}));
}

std::vector<vec4> read_color(const tinygltf::Model& model, int accessor, const std::string& what) {
  const bool rgb = accessor >= 0 && size_t(accessor) < model.accessors.size() &&
                   model.accessors[size_t(accessor)].type == TINYGLTF_TYPE_VEC3;
  const Elements e = read_finite(model, accessor, what,
                                 {rgb ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4,
                                  {kFloat, kUnsignedByte, kUnsignedShort},
                                  Ints::normalized});
  std::vector<vec4> out(e.count);
  for (size_t i = 0; i < e.count; ++i)
    out[i] = vec4(e.at(i, 0), e.at(i, 1), e.at(i, 2), rgb ? 1.0f : e.at(i, 3));
  return out;
}

std::vector<vec4> read_weights(const tinygltf::Model& model, int accessor,
                               const std::string& what) {
  return as_vec4(
      read_finite(model, accessor, what,
                  {TINYGLTF_TYPE_VEC4, {kFloat, kUnsignedByte, kUnsignedShort}, Ints::normalized}));
}

std::vector<u16vec4> read_joints(const tinygltf::Model& model, int accessor,
                                 const std::string& what) {
  const Elements e = read(model, accessor, what,
                          {TINYGLTF_TYPE_VEC4, {kUnsignedByte, kUnsignedShort}, Ints::plain});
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
      read(model, accessor, what,
           {TINYGLTF_TYPE_SCALAR, {kUnsignedByte, kUnsignedShort, kUnsignedInt}, Ints::plain});
  std::vector<uint32_t> out(e.count);
  for (size_t i = 0; i < e.count; ++i) out[i] = uint32_t(e.values[i]);
  return out;
}

std::vector<glm::mat4> read_mat4(const tinygltf::Model& model, int accessor,
                                 const std::string& what) {
  const Elements e =
      read_finite(model, accessor, what, {TINYGLTF_TYPE_MAT4, {kFloat}, Ints::plain});
  std::vector<glm::mat4> out(e.count);
  for (size_t i = 0; i < e.count; ++i) {
    for (int c = 0; c < 16; ++c) out[i][c / 4][c % 4] = float(e.at(i, c));
  }
  return out;
}

std::vector<float> read_scalars(const tinygltf::Model& model, int accessor,
                                const std::string& what) {
  const Elements e =
      read_finite(model, accessor, what, {TINYGLTF_TYPE_SCALAR, {kFloat}, Ints::plain});
  return std::vector<float>(e.values.begin(), e.values.end());
}

}  // namespace versor::gltf
