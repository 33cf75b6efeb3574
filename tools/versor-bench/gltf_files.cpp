#include "gltf_files.h"

#include <chrono>
#include <cstring>
#include <fstream>
#include <iterator>

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "measurements.h"
#include "versor/error.h"
#include "versor/gpu/commands.h"
#include "versor/render/resources/gpu_scene.h"
#include "versor/render/passes/morph_pass.h"
#include "versor/scene/animation.h"
#include "versor/scene/gltf_import.h"

namespace versor::bench {

namespace fs = std::filesystem;

namespace {

// Median wall times of importing each file (images left encoded), in milliseconds, the files
// loaded in turn so that allocator and page-cache effects fall on all alike.
std::vector<double> load_ms(const std::vector<fs::path>& files, int repetitions) {
  ImportOptions options;
  options.decode_images = false;
  std::vector<std::vector<double>> times(files.size());
  for (int r = -2; r < repetitions; ++r) {
    for (size_t f = 0; f < files.size(); ++f) {
      const auto t0 = std::chrono::steady_clock::now();
      const Scene scene = import_gltf(files[f], options);
      const auto t1 = std::chrono::steady_clock::now();
      if (r >= 0) times[f].push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    }
  }
  std::vector<double> out;
  for (auto& t : times) out.push_back(median(t));
  return out;
}

}  // namespace

// The bytes of everything but the images (which these forms do not change): the file, its
// external buffers, less the buffer views that hold embedded images.
uintmax_t file_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  uintmax_t bytes = text.size();
  nlohmann::json j;
  if (text.rfind("glTF", 0) == 0) {
    uint32_t length = 0;
    std::memcpy(&length, text.data() + 12, 4);
    j = nlohmann::json::parse(text.substr(20, length));
  } else {
    j = nlohmann::json::parse(text);
  }
  for (const auto& b : j.value("buffers", nlohmann::json::array())) {
    if (b.contains("uri") && b["uri"].get<std::string>().rfind("data:", 0) != 0)
      bytes += fs::file_size(file.parent_path() / b["uri"].get<std::string>());
  }
  for (const auto& image : j.value("images", nlohmann::json::array())) {
    if (image.contains("bufferView"))
      bytes -= j["bufferViews"][image["bufferView"].get<size_t>()]["byteLength"].get<uintmax_t>();
  }
  return bytes;
}

fs::path pack(const fs::path& model, const fs::path& dir, const char* form, const char* options) {
  const fs::path out = dir / (model.stem().string() + "." + form + ".glb");
  const std::string command = "gltfpack " + std::string(options) + " -i '" + model.string() +
                              "' -o '" + out.string() + "' > /dev/null 2>&1";
  if (std::system(command.c_str()) != 0)
    throw Error("gltfpack failed on " + model.string() +
                " (is the Debian package gltfpack installed?)");
  return out;
}

int run_gltf_files(gpu::Context& context, const fs::path& assets, int repetitions) {
  const fs::path dir = fs::temp_directory_path() / "versor-bench-gltf-files";
  fs::create_directories(dir);
  std::printf(
      "glTF load time (import, images left encoded), median of %d loads each, the forms "
      "of a model loaded in turn\n\n",
      repetitions);
  std::printf(
      "| model | form | file bytes | load (ms) | bytes / plain | load / plain |\n"
      "|---|---|---|---|---|---|\n");
  // The shared models with the most geometry.
  for (const char* model :
       {"FlightHelmet/FlightHelmet.gltf", "MorphStressTest/MorphStressTest.gltf",
        "WaterBottle/WaterBottle.gltf", "Fox/Fox.glb"}) {
    const fs::path file = assets / model;
    if (!fs::exists(file)) throw Error(file.string() + ": no such file (see --assets)");
    const fs::path packed = pack(file, dir, "q", ""), compressed = pack(file, dir, "cc", "-cc");
    const std::vector<double> ms_of = load_ms({file, packed, compressed}, repetitions);
    const double plain_ms = ms_of[0];
    const uintmax_t plain_bytes = file_bytes(file);
    const auto row = [&](const char* form, const fs::path& f, double ms) {
      const uintmax_t bytes = file_bytes(f);
      std::printf("| %s | %s | %ju | %.1f | %.3f | %.3f |\n", file.stem().string().c_str(), form,
                  bytes, ms, double(bytes) / double(plain_bytes), ms / plain_ms);
    };
    std::printf("| %s | as shared | %ju | %.1f | 1 | 1 |\n", file.stem().string().c_str(),
                plain_bytes, plain_ms);
    row("gltfpack (quantized)", packed, ms_of[1]);
    row("gltfpack -cc (meshopt)", compressed, ms_of[2]);
  }
  const fs::path draco = "/usr/share/assimp/models/glTF2/draco/2CylinderEngine.gltf";
  const fs::path draco_plain =
      "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
  if (fs::exists(draco) && fs::exists(draco_plain)) {
    const std::vector<double> ms_of = load_ms({draco_plain, draco}, repetitions);
    const double plain_ms = ms_of[0], ms = ms_of[1];
    const uintmax_t plain_bytes = file_bytes(draco_plain), bytes = file_bytes(draco);
    std::printf("| 2CylinderEngine (assimp-testmodels) | .glb | %ju | %.1f | 1 | 1 |\n",
                plain_bytes, plain_ms);
    std::printf("| 2CylinderEngine (assimp-testmodels) | Draco | %ju | %.1f | %.3f | %.3f |\n",
                bytes, ms, double(bytes) / double(plain_bytes), ms / plain_ms);
  }
  std::printf(
      "(file bytes: JSON and buffers, images left out: gltfpack's .glb files embed them, "
      "the shared .gltf files keep them beside)\n\n");

  // The morph pass against the skinning pass, per vertex, on the same device in one run.
  const fs::path stress = assets / "MorphStressTest/MorphStressTest.gltf";
  const fs::path skinned = assets / "CesiumMan/CesiumMan.glb";
  if (!fs::exists(stress) || !fs::exists(skinned))
    throw Error(stress.string() + " or " + skinned.string() + ": no such file (see --assets)");
  GpuTimer timer(context);
  Scene morph_scene = import_gltf(stress);
  if (!morph_scene.animations.empty()) pose_scene(morph_scene, 0, 1.0f);
  render::MorphPass morph(context);
  size_t vertices = 0, targets = 0;
  // The morph pass reading the compact base vertices (the default) and the float ones.
  const auto measure_morph = [&](VertexFormat format) {
    render::GpuScene morph_gpu(context, morph_scene, nullptr, render::GpuSceneOptions{format});
    morph_gpu.update_frame(morph_scene, {64, 64});
    vertices = targets = 0;
    for (const auto& m : morph_gpu.morphed()) {
      vertices += morph_scene.meshes[m.mesh].vertex_count();
      targets = std::max(targets, morph_scene.meshes[m.mesh].targets.size());
    }
    std::vector<double> morph_ms;
    for (int f = -2; f < repetitions; ++f) {
      const double ms = timer.measure_ms(
          "benchmarking morphing", [&](VkCommandBuffer cmd) { morph.record(cmd, morph_gpu); });
      if (f >= 0) morph_ms.push_back(ms);
    }
    return median(morph_ms);
  };
  const double morph_ms = measure_morph(VertexFormat::compact);
  const double morph_float_ms = measure_morph(VertexFormat::float32);
  Scene skin_scene = import_gltf(skinned);
  pose_scene(skin_scene, 0, 0.5f);
  const SkinTimes skin = measure_skinning(context, timer, skin_scene, repetitions);
  const double morph_ns = morph_ms * 1e6 / double(vertices);
  const double morph_float_ns = morph_float_ms * 1e6 / double(vertices);
  const double skin_ns = skin.gpu_dq * 1e6 / double(skin.vertices);
  std::printf("compute passes on %s, median of %d dispatches\n\n",
              context.device_description().c_str(), repetitions);
  std::printf(
      "| pass | model | vertices | GPU (ms) | ns per vertex | / dual-quaternion skinning |\n"
      "|---|---|---|---|---|---|\n");
  std::printf(
      "| morph (%zu targets, frames by Algorithm 2.1), compact base | MorphStressTest | %zu | %.3f "
      "| %.1f | %.2f "
      "|\n",
      targets, vertices, morph_ms, morph_ns, morph_ns / skin_ns);
  std::printf(
      "| morph from float vertices (%.3f of compact) | MorphStressTest | %zu | %.3f | %.1f | %.2f "
      "|\n",
      morph_float_ms / morph_ms, vertices, morph_float_ms, morph_float_ns,
      morph_float_ns / skin_ns);
  std::printf("| dual-quaternion skinning | CesiumMan | %zu | %.3f | %.1f | 1 |\n", skin.vertices,
              skin.gpu_dq, skin_ns);
  return 0;
}

}  // namespace versor::bench
