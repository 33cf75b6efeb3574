// The image formats a texture may come in beyond PNG and JPEG. EXT_texture_webp: WaterBottle with
// its base colour re-encoded as lossless WebP draws exactly as the PNG original, whether the WebP
// is the texture's only image (the file requiring the extension) or sits beside a fallback (here
// the bottle's normal map, so that drawing the fallback shows: with the extension removed the
// picture changes). KHR_texture_basisu: a KTX2 image cannot be transcoded here, so a texture with a
// fallback draws the fallback (the picture is the original's) with the extension named in the
// file's warning, and a texture without one is refused, naming the extension.
#include <gtest/gtest.h>
#include <webp/encode.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "assets.h"
#include "gpu_test.h"
#include "image_metric.h"
#include "refusal.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/scene/framing.h"
#include "versor/scene/gltf_import.h"

namespace versor::render {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using TextureFormatsTest = test::GpuTest;

// WaterBottle copied into a folder of its own (the loader reads only beside the file), with
// variants of its .gltf written by the tests.
class BottleCopy {
 public:
  explicit BottleCopy(const fs::path& source)
      : dir_(fs::temp_directory_path() / ("versor-texture-formats-" + std::to_string(::getpid()))) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const auto& entry : fs::directory_iterator(source.parent_path()))
      fs::copy_file(entry.path(), dir_ / entry.path().filename());
    std::ifstream in(source);
    original_ = json::parse(in);
  }
  ~BottleCopy() { fs::remove_all(dir_); }
  const json& original() const { return original_; }
  fs::path write(const std::string& name, const json& gltf) const {
    std::ofstream(dir_ / name) << gltf.dump();
    return dir_ / name;
  }
  void write_bytes(const std::string& name, const std::vector<uint8_t>& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }
  fs::path dir() const { return dir_; }

 private:
  fs::path dir_;
  json original_;
};

std::vector<uint8_t> lossless_webp(const fs::path& png) {
  std::ifstream in(png, std::ios::binary);
  ImageData image{png.string(), {std::istreambuf_iterator<char>(in), {}}, 0, 0, {}};
  decode(image);
  uint8_t* out = nullptr;
  const size_t size = WebPEncodeLosslessRGBA(image.rgba.data(), int(image.width), int(image.height),
                                             int(image.width * 4), &out);
  std::vector<uint8_t> bytes(out, out + size);
  WebPFree(out);
  return bytes;
}

void add_used(json& gltf, const char* extension, bool required) {
  gltf["extensionsUsed"].push_back(extension);
  if (required) gltf["extensionsRequired"].push_back(extension);
}

gpu::RgbaImage picture(gpu::Context& context, const fs::path& file) {
  ImportReport report;
  const Scene scene = test::load_framed(file, {}, &report);
  GpuScene gpu(context, scene);
  OffscreenRenderer renderer(context, {160, 240});
  return renderer.render(gpu, scene, nullptr, TangentPath::quat, LightingPath::forward);
}

constexpr image_metric::Tolerance kSame{0, 0.0};

TEST_F(TextureFormatsTest, WebpTexturesDrawAsTheirPngOriginal) {
  const auto source = test::asset_model("WaterBottle/WaterBottle.gltf");
  VERSOR_REQUIRE_MODEL(source);
  BottleCopy copy(source);
  copy.write_bytes("base.webp", lossless_webp(copy.dir() / "WaterBottle_baseColor.png"));
  const gpu::RgbaImage original = picture(context(), copy.write("original.gltf", copy.original()));

  json with_fallback = copy.original();  // the WebP beside a fallback: the normal map
  with_fallback["images"].push_back({{"uri", "base.webp"}, {"mimeType", "image/webp"}});
  const int webp = int(with_fallback["images"].size()) - 1;
  with_fallback["textures"][0] = {{"source", 2},
                                  {"extensions", {{"EXT_texture_webp", {{"source", webp}}}}}};
  add_used(with_fallback, "EXT_texture_webp", false);
  json only_webp = with_fallback;  // no fallback: the file requires the extension
  only_webp["textures"][0].erase("source");
  add_used(only_webp, "EXT_texture_webp", true);
  json fallback_drawn = with_fallback;  // the extension removed: the fallback is drawn
  fallback_drawn["textures"][0].erase("extensions");

  for (auto [name, gltf] : {std::pair{"with_fallback.gltf", &with_fallback},
                            std::pair{"only_webp.gltf", &only_webp}}) {
    const auto c = image_metric::compare(original, picture(context(), copy.write(name, *gltf)), kSame);
    EXPECT_TRUE(c.passed) << name << ": " << c.summary(kSame);
  }
  const auto ablated = image_metric::compare(
      original, picture(context(), copy.write("fallback.gltf", fallback_drawn)), {});
  EXPECT_FALSE(ablated.passed) << "the fallback (a normal map) must look different";
  std::printf("the fallback instead of the WebP: %s\n", ablated.summary({}).c_str());
}

TEST_F(TextureFormatsTest, BasisuTexturesDrawTheirFallbackOrAreRefusedNamingTheExtension) {
  const auto source = test::asset_model("WaterBottle/WaterBottle.gltf");
  VERSOR_REQUIRE_MODEL(source);
  BottleCopy copy(source);
  // A KTX2 file's identifier and a little more: enough to be recognized as one.
  std::vector<uint8_t> ktx2 = {0xAB, 'K', 'T', 'X', ' ', '2', '0', 0xBB, '\r', '\n', 0x1A, '\n'};
  ktx2.resize(64, 0);
  copy.write_bytes("base.ktx2", ktx2);
  const gpu::RgbaImage original = picture(context(), copy.write("original.gltf", copy.original()));

  json with_fallback = copy.original();
  with_fallback["images"].push_back({{"uri", "base.ktx2"}, {"mimeType", "image/ktx2"}});
  const int basis = int(with_fallback["images"].size()) - 1;
  with_fallback["textures"][0]["extensions"] = {{"KHR_texture_basisu", {{"source", basis}}}};
  add_used(with_fallback, "KHR_texture_basisu", false);
  const fs::path fallback_file = copy.write("with_fallback.gltf", with_fallback);
  ImportReport report;
  import_gltf(fallback_file, {}, &report);
  bool warned = false;
  for (const std::string& w : report.warnings)
    warned = warned || w.find("KHR_texture_basisu") != std::string::npos;
  EXPECT_TRUE(warned) << "the file's use of the extension is named in a warning";
  const auto c = image_metric::compare(original, picture(context(), fallback_file), kSame);
  EXPECT_TRUE(c.passed) << "the fallback PNG is drawn: " << c.summary(kSame);

  json without = with_fallback;
  without["textures"][0].erase("source");
  const std::string refused =
      test::error_message([&] { import_gltf(copy.write("without.gltf", without)); });
  EXPECT_NE(refused.find("texture 0 has only a KHR_texture_basisu (KTX2) image"), std::string::npos)
      << refused;
  EXPECT_NE(refused.find("without.gltf"), std::string::npos) << refused;
  json required = with_fallback;
  add_used(required, "KHR_texture_basisu", true);
  const std::string refused_required =
      test::error_message([&] { import_gltf(copy.write("required.gltf", required)); });
  EXPECT_NE(refused_required.find("KHR_texture_basisu"), std::string::npos) << refused_required;
}

}  // namespace
}  // namespace versor::render
