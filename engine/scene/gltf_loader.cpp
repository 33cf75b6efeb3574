#include "gltf_loader.h"

#include <algorithm>

#include "gltf_draco.h"
#include "gltf_meshopt.h"
#include "gltf_structure.h"
#include "image_decoding.h"
#include "versor/error.h"

namespace versor::gltf {

namespace fs = std::filesystem;

namespace {

// ---- loading, with every file access confined to the asset's folder ----

struct Confinement {
  fs::path root;        // canonical folder of the asset
  std::string refused;  // first URI refused, for the message
};

bool inside(const fs::path& root, const std::string& file) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(fs::path(file), error);
  if (error) return false;
  const auto mismatch = std::mismatch(root.begin(), root.end(), canonical.begin(), canonical.end());
  return mismatch.first == root.end();
}

bool file_exists(const std::string& file, void* user) {
  auto* c = static_cast<Confinement*>(user);
  if (!inside(c->root, file)) {
    if (c->refused.empty()) c->refused = file;
    return false;
  }
  std::error_code error;
  return fs::is_regular_file(file, error);
}

std::string expand_path(const std::string& path, void*) {
  return path;
}

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& file,
                     void* user) {
  auto* c = static_cast<Confinement*>(user);
  if (!inside(c->root, file)) {
    if (c->refused.empty()) c->refused = file;
    if (err)
      *err += "refusing to read " + file + ": it is outside the asset's folder " +
              c->root.string() + "\n";
    return false;
  }
  return tinygltf::ReadWholeFile(out, err, file, nullptr);
}

bool write_whole_file(std::string* err, const std::string&, const std::vector<unsigned char>&,
                      void*) {
  if (err) *err += "writing is not allowed while importing\n";
  return false;
}

// A KTX2 image (KHR_texture_basisu) is kept encoded whatever `user` says: a texture that has a
// fallback image draws that one, and one that has not is refused by the importer, naming the
// extension.
bool decode_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
  if (!*static_cast<bool*>(user) || is_ktx2(bytes, size_t(size))) {
    image->image.assign(bytes, bytes + size);  // kept encoded; width 0 marks it
    image->width = 0;
    return true;
  }
  uint32_t width = 0, height = 0;
  std::string why;
  if (!decode_rgba(bytes, size_t(size), width, height, image->image, why)) {
    if (err)
      *err += "cannot decode image " + std::to_string(index) + " ('" + image->uri + "'): " + why + "\n";
    return false;
  }
  image->width = int(width);
  image->height = int(height);
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  return true;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

tinygltf::Model load_model(const fs::path& file, bool decode_images,
                           std::vector<std::string>& warnings) {
  std::error_code error;
  if (!fs::exists(file, error)) throw Error(file.string() + ": no such file");
  if (!fs::is_regular_file(file, error)) throw Error(file.string() + ": not a regular file");
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), ::tolower);
  if (extension != ".gltf" && extension != ".glb") {
    throw Error(file.string() + ": not a glTF file (expected .gltf or .glb)");
  }
  nlohmann::json root = gltf::check_structure(file);
  // Both run: each makes its own stand-ins.
  const bool stand_ins =
      gltf::stand_in_fallback_buffers(root) | gltf::stand_in_draco_index_views(root);
  Confinement confinement{fs::weakly_canonical(fs::absolute(file)).parent_path(), {}};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks(tinygltf::FsCallbacks{file_exists, expand_path, read_whole_file,
                                              write_whole_file, &confinement});
  loader.SetImageLoader(decode_image, &decode_images);
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  if (!stand_ins) {
    ok = extension == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, file.string())
                             : loader.LoadASCIIFromFile(&model, &err, &warn, file.string());
  } else if (extension == ".glb") {
    const std::vector<unsigned char> bytes = gltf::glb_with_json(file, root.dump());
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()),
                                     file.parent_path().string());
  } else {
    const std::string text = root.dump();
    ok = loader.LoadASCIIFromString(&model, &err, &warn, text.data(), unsigned(text.size()),
                                    file.parent_path().string());
  }
  if (!warn.empty()) warnings.push_back(trim(warn));
  if (!confinement.refused.empty()) {
    throw Error(file.string() +
                ": refusing a URI outside the asset's folder: " + confinement.refused);
  }
  if (!ok)
    throw Error(file.string() + ": " + (err.empty() ? "cannot be parsed as glTF 2.0" : trim(err)));
  gltf::decode_meshopt_buffer_views(model, file.string());
  gltf::decode_draco_primitives(model, file.string());
  return model;
}

}  // namespace versor::gltf
