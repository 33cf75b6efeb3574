// versor-convert: glTF 2.0 in, Versor's processed .vsr scene out, with the statistics of the
// asset pipeline (tangent frames, hemisphere preprocessing, encodings).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "command_line.h"
#include "versor/error.h"
#include "versor/geometry/compact_vertices.h"
#include "versor/geometry/vertex_encoding.h"
#include "versor/scene/gltf_export.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/levels_of_detail.h"
#include "versor/scene/vsr_format.h"

namespace {

constexpr const char* kUsage = R"(usage: versor-convert IN.gltf|IN.glb -o OUT.vsr [options]

Reads a glTF 2.0 file, turns every vertex's normal and tangent into one quaternion plus a
handedness bit (generating tangents with MikkTSpace rules where the file has none, and flat
normals where it has no normals), runs the hemisphere preprocessing so that quaternions can be
interpolated across every triangle, and writes the scene as a .vsr file that versor-view loads
without further processing.

options:
  -o, --output FILE.vsr      where to write the scene
  --gltf-out FILE.gltf       also write the processed meshes as standard glTF 2.0: NORMAL,
                             TANGENT (w = handedness) regenerated from the quaternions, the
                             quaternion itself as the attribute _QTANGENT (VEC4 FLOAT, x y z w),
                             buffers and images as files beside it; with the compact vertex
                             format (the default), every attribute as the compact stream
                             decodes it: what the GPU draws
  --stats-json FILE.json     write per-primitive statistics: vertices and faces before and after,
                             triangles by number of negative quaternion pairs, odd triangles,
                             clones and edge splits, frame source and errors, encoding errors,
                             and the compact vertex stream's bytes per vertex and errors
  --no-sign-choice           take every quaternion with w >= 0 instead of choosing signs over
                             the mesh (plain Algorithm 2.2; for comparison)
  --vertex-format F          how -o stores vertices: compact (default: 16 bytes per vertex with one
                             UV set, 4 per further set, 8-bit joints and weights) or float (the
                             chapter's float4 layout), for comparison
  --no-hemisphere            skip the hemisphere preprocessing (the output is then unsafe for
                             the deferred pipeline)
  --gltf-scene N             convert the file's scene N (default: the file's own default
                             scene, else its first)
  --lods                     also store levels of detail in OUT.vsr: each rigid mesh simplified
                             to about half its triangles per level (up to 3 levels, meshoptimizer),
                             every level hemisphere-preprocessed again; drawn by the culling pass
                             at the coarsest level whose error covers at most a pixel
  --refuse-unrepresentable   fail on a node with non-uniform scale or shear instead of using
                             the nearest spatial (uniform scale = geometric mean of the axes)
  --quiet                    no progress display
  --help                     show this text

exit status: 0 converted, 1 bad arguments, 2 the input could not be converted
)";

[[noreturn]] void usage_error(const std::string& message) {
  versor::cli::usage_error("versor-convert", message, 1);
}

void show_progress(size_t done, size_t total) {
  constexpr int width = 30;
  const int filled = total ? int(width * done / total) : width;
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu primitives", filled, "##############################",
               width - filled, "", done, total);
  if (done == total) std::fputc('\n', stderr);
  std::fflush(stderr);
}

double average(size_t bytes, size_t vertices) {
  return vertices ? double(bytes) / double(vertices) : 0.0;
}

struct ConvertOptions {
  std::string input, output, stats_path, gltf_output;
  versor::ImportOptions import;
  bool quiet = false;
  bool lods = false;  // store levels of detail in the .vsr
  versor::VertexFormat vertex_format = versor::VertexFormat::compact;
};

ConvertOptions parse(int argc, char** argv) {
  ConvertOptions o;
  o.import.decode_images = false;
  versor::cli::for_each_argument(
      argc, argv, "versor-convert", kUsage, 1, [&](const std::string& arg, auto value) {
        if (arg == "-o" || arg == "--output") {
          o.output = value();
        } else if (arg == "--gltf-out") {
          o.gltf_output = value();
        } else if (arg == "--stats-json") {
          o.stats_path = value();
        } else if (arg == "--no-sign-choice") {
          o.import.choose_signs = false;
        } else if (arg == "--vertex-format") {
          o.vertex_format = versor::cli::choice_value<versor::VertexFormat>(
              arg, value(),
              {{"compact", versor::VertexFormat::compact},
               {"float", versor::VertexFormat::float32}},
              "versor-convert", 1);
        } else if (arg == "--no-hemisphere") {
          o.import.hemisphere = false;
        } else if (arg == "--gltf-scene") {
          o.import.gltf_scene = versor::cli::count_value(arg, value(), "versor-convert", 1);
        } else if (arg == "--lods") {
          o.lods = true;
        } else if (arg == "--refuse-unrepresentable") {
          o.import.unrepresentable = versor::UnrepresentableTransform::refuse;
        } else if (arg == "--quiet") {
          o.quiet = true;
        } else if (!arg.empty() && arg[0] == '-') {
          usage_error("unknown option '" + arg + "'");
        } else if (o.input.empty()) {
          o.input = arg;
        } else {
          usage_error("more than one input: '" + arg + "'");
        }
      });
  if (o.input.empty()) usage_error("needs an input .gltf or .glb file");
  if (o.output.empty() && o.stats_path.empty() && o.gltf_output.empty()) {
    usage_error("needs an output: -o OUT.vsr, --gltf-out OUT.gltf or --stats-json FILE.json");
  }
  if (!o.quiet && isatty(STDERR_FILENO)) o.import.progress = show_progress;
  return o;
}

// The .vsr (with levels of detail when asked) and the processed glTF.
void write_outputs(const ConvertOptions& o, const versor::Scene& scene,
                   const versor::ImportReport& report) {
  if (!o.output.empty() && o.lods) {
    versor::Scene with_levels = scene;
    const versor::LevelsOfDetailReport l = versor::add_levels_of_detail(with_levels);
    std::printf(
        "levels of detail: %zu meshes, %zu levels, %zu triangles at level 0 -> %zu in the "
        "levels; hemisphere preprocessing of the levels: %zu odd triangles, %zu clones, %zu "
        "edge splits\n",
        l.meshes, l.levels, l.triangles, l.level_triangles, l.hemisphere.odd_triangles,
        l.hemisphere.cloned_vertices, l.hemisphere.edge_splits);
    versor::save_vsr(o.output, with_levels, o.vertex_format);
  } else if (!o.output.empty()) {
    versor::save_vsr(o.output, scene, o.vertex_format);
  }
  if (!o.gltf_output.empty()) {
    // What the GPU sees: in the compact format, the meshes as the compact stream decodes them.
    versor::Scene exported = scene;
    if (o.vertex_format == versor::VertexFormat::compact) {
      for (versor::Mesh& mesh : exported.meshes)
        mesh = versor::decode_compact_vertices(mesh, versor::compact_vertices(mesh));
    }
    versor::export_processed_gltf(o.input, exported, report.primitives.size(), o.gltf_output);
  }
}

// What the conversion did to the primitives, summed and one by one.
struct ConversionStats {
  size_t vertices_in = 0, vertices_out = 0, faces_in = 0, faces_out = 0, odd = 0;
  size_t compact_bytes = 0, float_bytes = 0;
  versor::CompactEncodingError compact_worst;
  nlohmann::json primitives = nlohmann::json::array();
};

nlohmann::json primitive_json(const versor::PrimitiveReport& p, const versor::Mesh& mesh,
                              const versor::CompactVertices& compact,
                              const versor::CompactEncodingError& c) {
  const auto encoding =
      versor::measure_encoding_error(mesh.tangent_frames, versor::FrameEncoding::snorm16);
  const auto& h = p.hemisphere;
  return {{"name", p.name},
          {"vertices_in", p.vertices_in},
          {"faces_in", p.faces_in},
          {"vertices_after_frames", h.vertices_before},
          {"vertices_out", mesh.vertex_count()},
          {"faces_out", mesh.triangle_count()},
          {"triangles_by_negative_pairs", h.triangles_by_negative_pairs},
          {"odd_triangles", h.odd_triangles},
          {"cloned_vertices", h.cloned_vertices},
          {"edge_splits", h.edge_splits},
          {"mixed_handedness_triangles", h.mixed_handedness_triangles},
          {"tangent_source", versor::tangent_source_name(p.tangent_frames.source)},
          {"flat_normals", p.tangent_frames.flat_normals},
          {"degenerate_tangents", p.tangent_frames.degenerate_tangents},
          {"handedness_splits", p.tangent_frames.handedness_splits},
          {"max_normal_error_degrees", p.tangent_frames.max_normal_error_degrees},
          {"max_tangent_error_degrees", p.tangent_frames.max_tangent_error_degrees},
          {"snorm16_max_normal_error_degrees", encoding.max_normal_degrees},
          {"snorm16_max_tangent_error_degrees", encoding.max_tangent_degrees},
          {"compact",
           {{"bytes_per_vertex", compact.bytes_per_vertex()},
            {"float_bytes_per_vertex", versor::float_vertex_bytes(mesh)},
            {"max_normal_error_degrees", c.max_normal_degrees},
            {"max_tangent_error_degrees", c.max_tangent_degrees},
            {"max_position_error", c.max_position},
            {"max_position_error_steps", c.max_position_steps},
            {"max_uv_error", c.max_uv},
            {"max_uv_error_steps", c.max_uv_steps},
            {"max_weight_error", c.max_weight},
            {"quaternion_sign_changes", c.quaternion_sign_changes},
            {"wide_joints", compact.wide_joints()}}}};
}

ConversionStats measure(const versor::Scene& scene, const versor::ImportReport& report) {
  ConversionStats s;
  for (size_t i = 0; i < report.primitives.size(); ++i) {
    const versor::PrimitiveReport& p = report.primitives[i];
    const versor::Mesh& mesh = scene.meshes[i];
    const versor::CompactVertices compact = versor::compact_vertices(mesh);
    const versor::CompactEncodingError c = versor::measure_compact_error(mesh, compact);
    s.compact_bytes += compact.bytes_per_vertex() * mesh.vertex_count();
    s.float_bytes += versor::float_vertex_bytes(mesh) * mesh.vertex_count();
    versor::CompactEncodingError& w = s.compact_worst;
    w.max_normal_degrees = std::max(w.max_normal_degrees, c.max_normal_degrees);
    w.max_tangent_degrees = std::max(w.max_tangent_degrees, c.max_tangent_degrees);
    w.max_position_steps = std::max(w.max_position_steps, c.max_position_steps);
    w.max_uv_steps = std::max(w.max_uv_steps, c.max_uv_steps);
    w.max_weight = std::max(w.max_weight, c.max_weight);
    w.quaternion_sign_changes += c.quaternion_sign_changes;
    s.vertices_in += p.vertices_in, s.faces_in += p.faces_in, s.odd += p.hemisphere.odd_triangles;
    s.vertices_out += mesh.vertex_count(), s.faces_out += mesh.triangle_count();
    s.primitives.push_back(primitive_json(p, mesh, compact, c));
  }
  return s;
}

void print_summary(const ConvertOptions& o, const versor::ImportReport& report,
                   const ConversionStats& s, double seconds) {
  std::printf(
      "%s: %zu primitives, %zu -> %zu vertices (%+.2f%%), %zu -> %zu faces (%+.3f%%), %zu odd "
      "triangles, %.0f triangles/s\n",
      o.input.c_str(), report.primitives.size(), s.vertices_in, s.vertices_out,
      s.vertices_in ? 100.0 * (double(s.vertices_out) / double(s.vertices_in) - 1.0) : 0.0,
      s.faces_in, s.faces_out,
      s.faces_in ? 100.0 * (double(s.faces_out) / double(s.faces_in) - 1.0) : 0.0, s.odd,
      double(s.faces_in) / seconds);
  const versor::CompactEncodingError& w = s.compact_worst;
  std::printf(
      "compact vertex stream: %.1f bytes per vertex (float: %.1f); max error normal %.3f, "
      "tangent "
      "%.3f degrees, position %.2f and UV %.2f quantization steps, skin weight %.4f; %zu "
      "quaternion signs lost\n",
      average(s.compact_bytes, s.vertices_out), average(s.float_bytes, s.vertices_out),
      w.max_normal_degrees, w.max_tangent_degrees, w.max_position_steps, w.max_uv_steps,
      w.max_weight, w.quaternion_sign_changes);
  if (!o.output.empty()) std::printf("wrote %s\n", o.output.c_str());
  if (!o.gltf_output.empty()) std::printf("wrote %s\n", o.gltf_output.c_str());
}

void write_stats_json(const ConvertOptions& o, const versor::ImportReport& report,
                      const ConversionStats& s, double seconds) {
  const nlohmann::json stats = {
      {"input", o.input},
      {"sign_choice", o.import.choose_signs},
      {"hemisphere", o.import.hemisphere},
      {"seconds", seconds},
      {"frame_bytes_per_vertex",
       {{"float32", versor::frame_bytes_per_vertex(versor::FrameEncoding::float32)},
        {"snorm16", versor::frame_bytes_per_vertex(versor::FrameEncoding::snorm16)}}},
      {"compact_bytes_per_vertex", average(s.compact_bytes, s.vertices_out)},
      {"float_bytes_per_vertex", average(s.float_bytes, s.vertices_out)},
      {"mirrored_nodes", report.mirrored_nodes},
      {"primitives", s.primitives}};
  std::ofstream out(o.stats_path);
  out << stats.dump(2) << "\n";
  if (!out) throw versor::Error("cannot write " + o.stats_path);
}

}  // namespace

int main(int argc, char** argv) {
  const ConvertOptions options = parse(argc, argv);
  return versor::cli::run_reporting_errors("versor-convert", [&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    versor::ImportReport report;
    const versor::Scene scene = versor::import_gltf(options.input, options.import, &report);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (const std::string& warning : report.warnings)
      std::fprintf(stderr, "warning: %s\n", warning.c_str());
    for (const auto& t : report.transforms) {
      std::fprintf(stderr,
                   "warning: node '%s' has non-uniform scale or shear (axis scales differ by "
                   "%.2f%%, shear %.4f); using the nearest spatial\n",
                   t.node.c_str(), 100.0 * double(t.scale_deviation), double(t.shear));
    }
    write_outputs(options, scene, report);
    const ConversionStats stats = measure(scene, report);
    print_summary(options, report, stats, seconds);
    if (!options.stats_path.empty()) write_stats_json(options, report, stats, seconds);
    return 0;
  });
}
