#include "versor/scene/gltf_export.h"

#include <fstream>
#include <map>

#include "gltf_loader.h"
#include "versor/error.h"

namespace versor {

namespace fs = std::filesystem;

namespace {

// Appends data to the new buffer as one buffer view and one accessor; returns the accessor.
class AccessorWriter {
 public:
  AccessorWriter(tinygltf::Model& model, int buffer) : model_(model), buffer_(buffer) {}

  template <class T>
  int add(const std::vector<T>& values, int type, int component_type, int target,
          bool normalized = false) {
    std::vector<unsigned char>& data = model_.buffers[buffer_].data;
    while (data.size() % 4 != 0) data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = buffer_;
    view.byteOffset = data.size();
    view.byteLength = values.size() * sizeof(T);
    view.target = target;
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    data.insert(data.end(), bytes, bytes + view.byteLength);
    model_.bufferViews.push_back(view);
    tinygltf::Accessor accessor;
    accessor.bufferView = int(model_.bufferViews.size() - 1);
    accessor.componentType = component_type;
    accessor.type = type;
    accessor.count = values.size();
    accessor.normalized = normalized;
    model_.accessors.push_back(accessor);
    return int(model_.accessors.size() - 1);
  }

 private:
  tinygltf::Model& model_;
  int buffer_;
};

std::string extension_for(const tinygltf::Image& image) {
  if (image.mimeType == "image/jpeg") return ".jpg";
  if (image.mimeType == "image/png") return ".png";
  const std::string ext = fs::path(image.uri).extension().string();
  return ext.empty() || image.uri.rfind("data:", 0) == 0 ? ".png" : ext;
}

}  // namespace

void export_processed_gltf(const fs::path& input, const Scene& scene, size_t primitive_count,
                           const fs::path& output) {
  std::vector<std::string> warnings;
  tinygltf::Model model = gltf::load_model(input, /*decode_images=*/false, warnings);
  const fs::path dir = output.has_parent_path() ? output.parent_path() : fs::path(".");
  const std::string stem = output.stem().string();
  std::error_code error;
  fs::create_directories(dir, error);

  for (size_t i = 0; i < model.buffers.size(); ++i)
    model.buffers[i].uri = stem + "_buffer" + std::to_string(i) + ".bin";
  model.buffers.push_back(tinygltf::Buffer());
  const int processed = int(model.buffers.size() - 1);
  model.buffers[processed].uri = stem + "_processed.bin";
  AccessorWriter writer(model, processed);

  size_t k = 0;
  for (tinygltf::Mesh& gltf_mesh : model.meshes) {
    for (tinygltf::Primitive& p : gltf_mesh.primitives) {
      // Points and lines have no frames to process: written as the file has them.
      const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
      if (mode < TINYGLTF_MODE_TRIANGLES || mode > TINYGLTF_MODE_TRIANGLE_FAN) continue;
      if (k >= primitive_count || k >= scene.meshes.size()) {
        throw Error(output.string() + ": the scene has fewer processed primitives than " +
                    input.string());
      }
      const Mesh& mesh = scene.meshes[k++];
      const auto had = [&](const char* name) { return p.attributes.count(name) > 0; };
      std::vector<vec3> normals, positions = mesh.positions;
      std::vector<vec4> tangents, quaternions;
      for (const TangentFrame& f : mesh.tangent_frames) {
        normals.push_back(f.normal());
        tangents.push_back(vec4(f.tangent(), f.handedness));
        quaternions.push_back(to_vec4(f.rotation));
      }
      std::map<std::string, int> attributes;
      auto attribute = [&](const std::string& name, const auto& values, int type,
                           int component_type = TINYGLTF_COMPONENT_TYPE_FLOAT) {
        attributes[name] = writer.add(values, type, component_type, TINYGLTF_TARGET_ARRAY_BUFFER);
      };
      attribute("POSITION", positions, TINYGLTF_TYPE_VEC3);
      const Bounds b = bounds(mesh);
      model.accessors[attributes["POSITION"]].minValues = {b.min.x, b.min.y, b.min.z};
      model.accessors[attributes["POSITION"]].maxValues = {b.max.x, b.max.y, b.max.z};
      attribute("NORMAL", normals, TINYGLTF_TYPE_VEC3);
      attribute("TANGENT", tangents, TINYGLTF_TYPE_VEC4);
      attribute("_QTANGENT", quaternions, TINYGLTF_TYPE_VEC4);
      for (size_t set = 0; set < kUvSetCount; ++set) {
        const std::string name = uv_set_name(set);
        if (had(name.c_str()) && !mesh.uv_sets[set].empty())
          attribute(name, mesh.uv_sets[set], TINYGLTF_TYPE_VEC2);
      }
      if (!mesh.colors.empty()) attribute("COLOR_0", mesh.colors, TINYGLTF_TYPE_VEC4);
      constexpr int kJoint = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
      for (size_t set = 0; set < mesh.influence_set_count(); ++set) {
        attribute(vertex_stream_name(joints_stream(set)), mesh.influences[set].joints,
                  TINYGLTF_TYPE_VEC4, kJoint);
        attribute(vertex_stream_name(weights_stream(set)), mesh.influences[set].weights,
                  TINYGLTF_TYPE_VEC4);
      }
      p.attributes = attributes;
      p.indices =
          writer.add(mesh.indices, TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                     TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
      p.mode = TINYGLTF_MODE_TRIANGLES;
      // Morph targets follow the processed vertices (splits and clones carry their deltas).
      p.targets.clear();
      for (const MorphTarget& target : mesh.targets) {
        std::map<std::string, int> deltas;
        if (!target.positions.empty()) {
          deltas["POSITION"] =
              writer.add(target.positions, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TARGET_ARRAY_BUFFER);
          vec3 lo(target.positions[0]), hi(target.positions[0]);
          for (const vec3& d : target.positions) lo = glm::min(lo, d), hi = glm::max(hi, d);
          model.accessors[deltas["POSITION"]].minValues = {lo.x, lo.y, lo.z};
          model.accessors[deltas["POSITION"]].maxValues = {hi.x, hi.y, hi.z};
        }
        if (!target.normals.empty())
          deltas["NORMAL"] =
              writer.add(target.normals, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TARGET_ARRAY_BUFFER);
        if (!target.tangents.empty())
          deltas["TANGENT"] =
              writer.add(target.tangents, TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TARGET_ARRAY_BUFFER);
        p.targets.push_back(deltas);
      }
    }
  }

  // Images that are files or data URIs are written out under new names; those inside buffer
  // views stay there.
  for (size_t i = 0; i < model.images.size(); ++i) {
    tinygltf::Image& image = model.images[i];
    if (image.bufferView >= 0) {
      image.image.clear();
      continue;
    }
    const std::string name = stem + "_image" + std::to_string(i) + extension_for(image);
    std::ofstream out(dir / name, std::ios::binary);
    out.write(reinterpret_cast<const char*>(image.image.data()),
              std::streamsize(image.image.size()));
    if (!out) throw Error("cannot write " + (dir / name).string());
    image.uri = name;
    image.image.clear();
  }
  model.asset.generator = "versor-convert (quaternion frames, hemisphere preprocessing)";

  tinygltf::TinyGLTF writer_context;
  if (!writer_context.WriteGltfSceneToFile(&model, output.string(), /*embedImages=*/false,
                                           /*embedBuffers=*/false,
                                           /*prettyPrint=*/true, /*writeBinary=*/false)) {
    throw Error("cannot write " + output.string());
  }
}

}  // namespace versor
