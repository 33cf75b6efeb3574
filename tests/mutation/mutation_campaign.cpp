// The full-path mutation campaign: mutants of real glTF and .vsr files (mutators.h) taken through
// everything a user's file goes through, load, validation, upload, posing and a small frame in
// both pipelines and both frame kinds, on one Renderer (which must survive every refusal), with the
// validation layer on. Built with AddressSanitizer and UndefinedBehaviorSanitizer (preset asan) it
// stops at the first memory error; the mutant being drawn is on disk in the work folder.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <random>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "mutators.h"
#include "versor/error.h"
#include "versor/renderer.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/vsr_format.h"

namespace fs = std::filesystem;
using versor::mutation::Bytes;

namespace {

const char* kProgram = "versor-mutation-campaign";

void print_usage() {
  std::printf(
      "usage: %s --kind gltf|vsr [--mutants N] [--seed S] [--work DIR] SEED_FILE...\n\n"
      "Mutates the seed files (.glb, .gltf with its buffer and image files beside it; for --kind\n"
      "vsr the glTF seeds are converted to .vsr in memory, and the built-in scene is a seed too)\n"
      "and takes every mutant through load, validation, upload, posing and one 32x24 frame in the\n"
      "forward and deferred pipelines with quaternion and TBN frames, on one Renderer with the\n"
      "validation layer on. Prints how many mutants were refused at load, refused later and "
      "drawn.\n"
      "Exit status 1 when a mutant raised anything but versor::Error, was refused with a message\n"
      "that does not name the file, made a validation message or broke the Renderer (a refusal\n"
      "must leave it drawing); 2 for bad arguments.\n\n"
      "  --mutants N   mutants in all (default 200), taken from the seeds in turn\n"
      "  --seed S      random seed (default 1)\n"
      "  --work DIR    where mutants are written (default: a folder in the temporary directory)\n",
      kProgram);
}

Bytes read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw versor::Error(file.string() + ": cannot be read");
  return Bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write(const fs::path& file, const Bytes& bytes) {
  std::ofstream out(file, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  if (!out) throw versor::Error("cannot write " + file.string());
}

struct Seed {
  std::string name;
  Bytes bytes;
  bool binary = false;                  // .glb
  std::vector<std::string> file_names;  // sidecar files of a .gltf
  std::vector<Bytes> files;
};

Seed gltf_seed(const fs::path& file) {
  Seed s;
  s.name = file.filename().string();
  s.bytes = read(file);
  s.binary = file.extension() == ".glb";
  if (s.binary) return s;
  const auto root = nlohmann::json::parse(s.bytes.begin(), s.bytes.end());
  for (const char* list : {"buffers", "images"}) {
    if (!root.contains(list)) continue;
    for (const auto& item : root[list]) {
      if (!item.contains("uri")) continue;
      const std::string uri = item["uri"];
      if (uri.rfind("data:", 0) == 0) continue;
      s.file_names.push_back(uri);
      s.files.push_back(read(file.parent_path() / uri));
    }
  }
  return s;
}

struct Counts {
  size_t mutants = 0, refused_at_load = 0, refused_later = 0, drawn = 0, findings = 0;
  std::map<std::string, size_t> reasons;  // the first words of each refusal, for the report
};

// The kind of refusal: the message after the file name with names and numbers blanked out.
std::string reason(const std::string& message, const std::string& file) {
  const std::string m = message.rfind(file, 0) == 0 ? message.substr(file.size()) : message;
  std::string out;
  bool quoted = false;
  for (char c : m) {
    if (c == '\'') {
      quoted = !quoted;
      if (quoted) out += "'.'";
    } else if (!quoted && !(c >= '0' && c <= '9' && !out.empty() && out.back() == '#')) {
      out += c >= '0' && c <= '9' ? '#' : c;
    }
    if (out.size() >= 90) break;
  }
  return out;
}

int run(int argc, char** argv) {
  std::string kind;
  size_t mutants = 200;
  unsigned seed = 1;
  fs::path work = fs::temp_directory_path() / ("versor-mutants-" + std::to_string(::getpid()));
  std::vector<fs::path> seed_files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      print_usage();
      return 0;
    } else if (a == "--kind") {
      kind = versor::cli::option_value(argc, argv, i, kProgram, 2);
    } else if (a == "--mutants") {
      mutants = std::stoul(versor::cli::option_value(argc, argv, i, kProgram, 2));
    } else if (a == "--seed") {
      seed = unsigned(std::stoul(versor::cli::option_value(argc, argv, i, kProgram, 2)));
    } else if (a == "--work") {
      work = versor::cli::option_value(argc, argv, i, kProgram, 2);
    } else if (!a.empty() && a[0] == '-') {
      versor::cli::usage_error(kProgram, "unknown option " + a, 2);
    } else {
      seed_files.push_back(a);
    }
  }
  if (kind != "gltf" && kind != "vsr")
    versor::cli::usage_error(kProgram, "--kind wants gltf or vsr", 2);
  if (seed_files.empty()) versor::cli::usage_error(kProgram, "no seed files", 2);

  std::vector<Seed> seeds;
  for (const fs::path& f : seed_files) {
    Seed s = gltf_seed(f);
    if (kind == "vsr") {
      versor::ImportOptions options;
      options.decode_images = false;
      s.bytes = versor::encode_vsr(versor::import_gltf(f, options));
      s.files.clear();
      s.file_names.clear();
    }
    seeds.push_back(std::move(s));
  }
  if (kind == "vsr")
    seeds.push_back(Seed{"default scene", versor::encode_vsr(versor::make_default_scene())});
  fs::create_directories(work);

  versor::RendererOptions options;
  options.validation = true;
  versor::Renderer renderer(options);
  versor::gpu::ValidationLog& log = renderer.context().validation_log();
  std::mt19937 random(seed);
  Counts counts;
  const auto start = std::chrono::steady_clock::now();
  const VkExtent2D size{32, 24};
  const auto draw_all = [&] {
    for (auto path :
         {versor::render::LightingPath::forward, versor::render::LightingPath::deferred}) {
      for (auto frame : {versor::render::TangentPath::quat, versor::render::TangentPath::tbn}) {
        renderer.options().lighting = path;
        renderer.options().tangents = frame;
        renderer.render_image(size);
      }
    }
  };
  draw_all();  // the built-in scene, so that a refusal has something to keep drawing
  for (size_t n = 0; n < mutants; ++n) {
    Seed& s = seeds[n % seeds.size()];
    std::vector<Bytes> files = s.files;
    const versor::mutation::Mutant m =
        kind == "vsr" ? versor::mutation::mutate_vsr(s.bytes, random)
                      : versor::mutation::mutate_gltf(s.bytes, s.binary, files, random);
    const fs::path file = work / (kind == "vsr" ? "mutant.vsr"
                                  : s.binary    ? "mutant.glb"
                                                : "mutant.gltf");
    write(file, m.bytes);
    for (size_t f = 0; f < files.size(); ++f) {
      fs::create_directories((work / s.file_names[f]).parent_path());
      write(work / s.file_names[f], files[f]);
    }
    ++counts.mutants;
    const size_t messages = log.count();
    bool loaded = false;
    try {
      renderer.load_scene(file);
      loaded = true;
      if (!renderer.scene().animations.empty()) renderer.pose(0, 0.37f);
      draw_all();
      ++counts.drawn;
    } catch (const versor::Error& e) {
      ++(loaded ? counts.refused_later : counts.refused_at_load);
      ++counts.reasons[reason(e.what(), file.string())];
      // A refusal of a file must say which file.
      if (!loaded && std::string(e.what()).find(file.string()) == std::string::npos) {
        ++counts.findings;
        std::fprintf(stderr, "finding: %s mutant %zu (%s) refused without naming the file: %s\n",
                     s.name.c_str(), n, m.description.c_str(), e.what());
      }
    } catch (const std::exception& e) {
      ++counts.findings;
      std::fprintf(stderr, "finding: %s mutant %zu (%s) raised %s\n", s.name.c_str(), n,
                   m.description.c_str(), e.what());
    }
    if (log.count() != messages) {
      ++counts.findings;
      std::fprintf(stderr, "finding: %s mutant %zu (%s) made %zu validation message(s)\n",
                   s.name.c_str(), n, m.description.c_str(), log.count() - messages);
    }
    // Whatever the mutant did, the Renderer still draws (its previous or its new scene).
    try {
      draw_all();
    } catch (const std::exception& e) {
      ++counts.findings;
      std::fprintf(stderr, "finding: after %s mutant %zu (%s) the Renderer no longer draws: %s\n",
                   s.name.c_str(), n, m.description.c_str(), e.what());
      renderer.set_scene(versor::make_default_scene());
    }
    if ((n + 1) % 500 == 0)
      std::fprintf(stderr, "%zu mutants, %.0f s\n", n + 1,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: %zu mutants of %zu seed(s) in %.0f s: %zu refused at load, %zu refused later, "
      "%zu drawn, %zu findings\n",
      kind.c_str(), counts.mutants, seeds.size(), seconds, counts.refused_at_load,
      counts.refused_later, counts.drawn, counts.findings);
  std::vector<std::pair<size_t, std::string>> top;
  for (const auto& [r, c] : counts.reasons) top.emplace_back(c, r);
  std::sort(top.rbegin(), top.rend());
  for (size_t i = 0; i < std::min<size_t>(top.size(), 12); ++i)
    std::printf("  %6zu  %s\n", top[i].first, top[i].second.c_str());
  fs::remove_all(work);
  return counts.findings == 0 &&
                 counts.drawn + counts.refused_later + counts.refused_at_load == counts.mutants
             ? 0
             : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return versor::cli::run_reporting_errors(kProgram, [&] { return run(argc, argv); });
}
