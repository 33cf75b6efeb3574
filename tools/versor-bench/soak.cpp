#include "soak.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "process_memory.h"
#include "versor/error.h"
#include "versor/renderer.h"
#include "versor/scene/default_scene.h"

namespace versor::bench {

namespace {

using cli::resident_bytes;

// How far resident memory may stray from its level: driver caches and allocator arenas move it
// by a few MiB from cycle to cycle; a leak of one model's data per cycle is tens of MiB.
constexpr size_t kResidentSlack = size_t(16) << 20;

// Under AddressSanitizer freed memory waits in a quarantine of hundreds of MiB, so resident
// memory says nothing about leaks there (LeakSanitizer does): it is reported, not judged.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kJudgeResident = false;
#else
constexpr bool kJudgeResident = true;
#endif

}  // namespace

int run_soak(Renderer& renderer, const std::filesystem::path& assets, int cycles, int frames) {
  const std::vector<std::filesystem::path> models = {
      assets / "Box/Box.glb", assets / "BoxTextured/BoxTextured.glb",
      assets / "CesiumMan/CesiumMan.glb", assets / "Duck/Duck.glb",
      assets / "NormalTangentMirrorTest/NormalTangentMirrorTest.glb"};
  for (const auto& m : models) {
    if (!std::filesystem::exists(m)) throw Error(m.string() + ": no such file (see --assets)");
  }
  const std::filesystem::path damaged = std::filesystem::temp_directory_path() /
                                        ("versor-soak-" + std::to_string(::getpid()) + ".glb");
  {
    std::ifstream in(models[1], std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes.resize(bytes.size() * 3 / 4);  // truncated: refused
    std::ofstream(damaged, std::ios::binary) << bytes;
  }
  const VkExtent2D sizes[] = {{64, 48}, {97, 61}, {160, 120}};
  std::printf(
      "soak on %s: %d cycles of %zu models x 3 sizes x 2 pipelines x 2 frame kinds x %d "
      "frames, with failing loads and edits between models\n\n",
      renderer.context().device_description().c_str(), cycles, models.size(), frames);
  std::printf(
      "| cycle | frames | refused | resident MiB | live allocations | live MiB | s |\n"
      "|---|---|---|---|---|---|---|\n");
  size_t first_allocations = 0, first_resident = 0;
  bool steady = true;
  size_t total_frames = 0;
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    const auto start = std::chrono::steady_clock::now();
    size_t drawn = 0, refused = 0;
    const auto expect_refusal = [&](auto&& call) {
      try {
        call();
      } catch (const Error&) {
        ++refused;
        return;
      }
      throw Error("soak: a call that must fail succeeded");
    };
    for (const auto& model : models) {
      renderer.load_scene(model);
      for (const VkExtent2D size : sizes) {
        for (auto path : {render::LightingPath::forward, render::LightingPath::deferred}) {
          for (auto kind : {render::TangentPath::quat, render::TangentPath::tbn}) {
            renderer.options().lighting = path;
            renderer.options().tangents = kind;
            for (int f = 0; f < frames; ++f) {
              if (!renderer.scene().animations.empty()) renderer.pose(0, 0.1f * float(f));
              renderer.render_image(size);
              ++drawn;
            }
          }
        }
      }
      expect_refusal([&] { renderer.load_scene(damaged); });
      expect_refusal([&] { renderer.load_scene(assets / "no-such-model.glb"); });
      expect_refusal([&] {
        renderer.scene().instances[0].material = 99999;
        renderer.scene_changed();
      });
      renderer.render_image(sizes[0]);  // still drawing the model
      ++drawn;
    }
    renderer.set_scene(make_default_scene());  // the same state at the end of every cycle
    renderer.render_image(sizes[0]);
    ++drawn;
    total_frames += drawn;
    const gpu::MemoryStats stats = renderer.context().allocator().stats();
    const size_t resident = resident_bytes();
    if (cycle == 1) {
      first_allocations = stats.live_allocations;
      first_resident = resident;
    } else if (stats.live_allocations != first_allocations ||
               (kJudgeResident && resident > first_resident + kResidentSlack)) {
      steady = false;
    }
    std::printf("| %d | %zu | %zu | %.1f | %zu | %.1f | %.1f |\n", cycle, drawn, refused,
                double(resident) / (1 << 20), stats.live_allocations,
                double(stats.live_bytes) / (1 << 20),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    std::fflush(stdout);
  }
  std::filesystem::remove(damaged);
  std::printf("\n%zu frames; after the first cycle live allocations and resident memory %s\n",
              total_frames,
              steady ? (kJudgeResident ? "came back to their level (within 16 MiB)"
                                       : "came back to their level (resident memory not judged "
                                         "under AddressSanitizer)")
                     : "did NOT come back to their level (or grew by more than 16 MiB)");
  return steady ? 0 : 1;
}

}  // namespace versor::bench
