#include "vertex_formats.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "gltf_files.h"
#include "measurements.h"
#include "versor/error.h"
#include "versor/geometry/hemisphere.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/framing.h"
#include "versor/scene/scene_file.h"
#include "versor/scene/vsr_format.h"

namespace versor::bench {

namespace fs = std::filesystem;
using render::LightingPath;
using render::TangentPath;

namespace {

constexpr VertexFormat kFormats[2] = {VertexFormat::compact, VertexFormat::float32};

// The default scene with its torus tessellated `n` x `n` (1,024: just over a million vertices).
Scene fine_torus_scene(uint32_t n) {
  Scene scene = make_default_scene();
  scene.name = "default, fine torus";
  Mesh fine = torus(0.9f, 0.32f, n, n);
  fine.name = "torus " + std::to_string(n) + "x" + std::to_string(n);
  make_hemisphere_consistent(fine);
  scene.meshes[1] = std::move(fine);
  return scene;
}

size_t vertex_count(const Scene& scene) {
  size_t n = 0;
  for (const Mesh& mesh : scene.meshes) n += mesh.vertex_count();
  return n;
}

}  // namespace

int run_vertex_formats(Renderer& renderer, const fs::path& assets, int frames, VkExtent2D size,
                       bool short_run) {
  const fs::path helmet = assets / "FlightHelmet/FlightHelmet.gltf";
  if (!fs::exists(helmet)) throw Error(helmet.string() + ": no such file (see --assets)");
  ImportOptions import;
  import.decode_images = false;
  struct Entry {
    std::string name;
    Scene scene;
    fs::path gltf;  // empty for a built-in scene
  };
  std::vector<Entry> entries;
  entries.push_back({"FlightHelmet", load_scene_file(helmet, import), helmet});
  use_default_view(entries.back().scene);
  if (short_run)
    entries.push_back({"256x256 torus", fine_torus_scene(256), {}});
  else
    entries.push_back({"1M-vertex torus", fine_torus_scene(1024), {}});

  std::printf(
      "compact against float vertices at %ux%u on %s, median of %d frames each, the "
      "formats alternating frame by frame\n\n",
      size.width, size.height, renderer.context().device_description().c_str(), frames);
  std::printf(
      "| scene | vertices | format | vertex bytes on the device (per vertex) | index bytes | "
      "upload (ms) | forward (ms) | deferred (ms) | .vsr bytes |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  choose(renderer, TangentPath::quat, LightingPath::forward);
  for (Entry& e : entries) {
    const size_t vertices = vertex_count(e.scene);
    // Rounds of the scene set in each format in turn (the upload timed: set_scene validates it
    // and makes its GpuScene; the textures are the same work for both), each drawn once to warm
    // up, then forward and deferred; the first round warms up the frames.
    std::vector<double> upload[2], forward[2], deferred[2];
    uint64_t vertex_bytes[2] = {0, 0}, index_bytes[2] = {0, 0};
    for (int k = -1; k < frames; ++k) {
      for (int f = 0; f < 2; ++f) {
        renderer.options().vertex_format = kFormats[f];  // read when a scene is set
        Scene scene = e.scene;
        const auto t0 = std::chrono::steady_clock::now();
        renderer.set_scene(std::move(scene));
        upload[f].push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
        vertex_bytes[f] = renderer.gpu_scene().vertex_bytes();
        index_bytes[f] = renderer.gpu_scene().index_bytes();
        renderer.render_image(size);
        const double a = frame_ms(renderer, size, TangentPath::quat, LightingPath::forward);
        const double b = frame_ms(renderer, size, TangentPath::quat, LightingPath::deferred);
        if (k < 0) continue;
        forward[f].push_back(a);
        deferred[f].push_back(b);
      }
    }
    double forward_ms[2], deferred_ms[2];
    size_t vsr_bytes[2];
    for (int f = 0; f < 2; ++f) {
      forward_ms[f] = median(forward[f]);
      deferred_ms[f] = median(deferred[f]);
      vsr_bytes[f] = encode_vsr(e.scene, kFormats[f]).size();
      std::printf("| %s | %zu | %s | %llu (%.1f) | %llu | %.1f | %.2f | %.2f | %zu |\n",
                  e.name.c_str(), vertices, to_string(kFormats[f]),
                  (unsigned long long)vertex_bytes[f], double(vertex_bytes[f]) / double(vertices),
                  (unsigned long long)index_bytes[f], median(upload[f]), forward_ms[f],
                  deferred_ms[f], vsr_bytes[f]);
    }
    std::printf("| %s | | compact / float | %.3f | | %.3f | %.3f | %.3f | %.3f |\n", e.name.c_str(),
                double(vertex_bytes[0]) / double(vertex_bytes[1]),
                median(upload[0]) / median(upload[1]), forward_ms[0] / forward_ms[1],
                deferred_ms[0] / deferred_ms[1], double(vsr_bytes[0]) / double(vsr_bytes[1]));
    if (!e.gltf.empty()) {
      // The .vsr against the file it came from and against gltfpack's quantized form, images left
      // out of every count (the .vsr keeps them encoded, as the files do).
      const fs::path dir = fs::temp_directory_path() / "versor-bench-vertex-formats";
      fs::create_directories(dir);
      const uintmax_t gltf = file_bytes(e.gltf);
      const uintmax_t packed = file_bytes(pack(e.gltf, dir, "q", ""));
      size_t image_bytes = 0;
      for (const ImageData& image : e.scene.images) image_bytes += image.encoded.size();
      const size_t vsr = vsr_bytes[0] - image_bytes;
      std::printf(
          "\n%s without images: glTF %ju bytes, gltfpack (quantized) %ju, compact .vsr %zu "
          "(%.3f of the glTF, %.3f of gltfpack's; float .vsr %zu); the compact .vsr also holds "
          "the reference pipeline's NORMAL and TANGENT (octahedral, 8 bytes per vertex)\n\n",
          e.name.c_str(), gltf, packed, vsr, double(vsr) / double(gltf),
          double(vsr) / double(packed), vsr_bytes[1] - image_bytes);
    }
  }
  return 0;
}

}  // namespace versor::bench
