#include "versor/gpu/image_file.h"

#include <cstring>

#include <stb_image.h>
#include <stb_image_write.h>

#include "versor/error.h"

namespace versor::gpu {

void write_png(const std::filesystem::path& file, const RgbaImage& image) {
  if (image.width == 0 || image.height == 0 ||
      image.pixels.size() != size_t(image.width) * image.height * 4) {
    throw Error("cannot write " + file.string() +
                ": the image is empty or its size is inconsistent");
  }
  std::error_code error;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), error);
  const int stride = static_cast<int>(image.width * 4);
  if (!stbi_write_png(file.string().c_str(), static_cast<int>(image.width),
                      static_cast<int>(image.height), 4, image.pixels.data(), stride)) {
    throw Error("cannot write PNG " + file.string() + " (directory missing or not writable?)");
  }
}

RgbaImage read_png(const std::filesystem::path& file) {
  int width = 0, height = 0, channels = 0;
  stbi_uc* data = stbi_load(file.string().c_str(), &width, &height, &channels, 4);
  if (!data) {
    const char* reason = stbi_failure_reason();
    throw Error(
        "cannot read image " + file.string() + ": " +
        (std::filesystem::exists(file) ? (reason ? reason : "unknown error") : "no such file"));
  }
  RgbaImage image;
  image.width = static_cast<uint32_t>(width);
  image.height = static_cast<uint32_t>(height);
  image.pixels.resize(size_t(width) * size_t(height) * 4);
  std::memcpy(image.pixels.data(), data, image.pixels.size());
  stbi_image_free(data);
  return image;
}

}  // namespace versor::gpu
