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

}  // namespace

int main(int argc, char** argv) {
  std::string input, output, stats_path, gltf_output;
  versor::ImportOptions options;
  options.decode_images = false;
  bool quiet = false;
  bool lods = false;  // store levels of detail in the .vsr
  versor::VertexFormat vertex_format = versor::VertexFormat::compact;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&] {
      return versor::cli::option_value(argc, argv, i, "versor-convert", 1);
    };
    if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (arg == "-o" || arg == "--output") {
      output = value();
    } else if (arg == "--gltf-out") {
      gltf_output = value();
    } else if (arg == "--stats-json") {
      stats_path = value();
    } else if (arg == "--no-sign-choice") {
      options.choose_signs = false;
    } else if (arg == "--vertex-format") {
      const std::string format = value();
      if (format == "compact")
        vertex_format = versor::VertexFormat::compact;
      else if (format == "float")
        vertex_format = versor::VertexFormat::float32;
      else
        usage_error("--vertex-format wants compact or float, got '" + format + "'");
    } else if (arg == "--no-hemisphere") {
      options.hemisphere = false;
    } else if (arg == "--gltf-scene") {
      options.gltf_scene = versor::cli::count_value(arg, value(), "versor-convert", 1);
    } else if (arg == "--lods") {
      lods = true;
    } else if (arg == "--refuse-unrepresentable") {
      options.unrepresentable = versor::UnrepresentableTransform::refuse;
    } else if (arg == "--quiet") {
      quiet = true;
    } else if (!arg.empty() && arg[0] == '-') {
      usage_error("unknown option '" + arg + "'");
    } else if (input.empty()) {
      input = arg;
    } else {
      usage_error("more than one input: '" + arg + "'");
    }
  }
  if (input.empty()) usage_error("needs an input .gltf or .glb file");
  if (output.empty() && stats_path.empty() && gltf_output.empty()) {
    usage_error("needs an output: -o OUT.vsr, --gltf-out OUT.gltf or --stats-json FILE.json");
  }
  if (!quiet && isatty(STDERR_FILENO)) options.progress = show_progress;

  return versor::cli::run_reporting_errors("versor-convert", [&]() -> int {
    const auto start = std::chrono::steady_clock::now();
    versor::ImportReport report;
    const versor::Scene scene = versor::import_gltf(input, options, &report);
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
    if (!output.empty() && lods) {
      versor::Scene with_levels = scene;
      const versor::LevelsOfDetailReport l = versor::add_levels_of_detail(with_levels);
      std::printf(
          "levels of detail: %zu meshes, %zu levels, %zu triangles at level 0 -> %zu in the "
          "levels; hemisphere preprocessing of the levels: %zu odd triangles, %zu clones, %zu "
          "edge splits\n",
          l.meshes, l.levels, l.triangles, l.level_triangles, l.hemisphere.odd_triangles,
          l.hemisphere.cloned_vertices, l.hemisphere.edge_splits);
      versor::save_vsr(output, with_levels, vertex_format);
    } else if (!output.empty()) {
      versor::save_vsr(output, scene, vertex_format);
    }
    if (!gltf_output.empty()) {
      // What the GPU sees: in the compact format, the meshes as the compact stream decodes them.
      versor::Scene exported = scene;
      if (vertex_format == versor::VertexFormat::compact) {
        for (versor::Mesh& mesh : exported.meshes)
          mesh = versor::decode_compact_vertices(mesh, versor::compact_vertices(mesh));
      }
      versor::export_processed_gltf(input, exported, report.primitives.size(), gltf_output);
    }

    size_t vertices_in = 0, vertices_out = 0, faces_in = 0, faces_out = 0, odd = 0;
    size_t compact_bytes = 0, float_bytes = 0;
    versor::CompactEncodingError compact_worst;
    nlohmann::json primitives = nlohmann::json::array();
    for (size_t i = 0; i < report.primitives.size(); ++i) {
      const versor::PrimitiveReport& p = report.primitives[i];
      const versor::Mesh& mesh = scene.meshes[i];
      const auto encoding =
          versor::measure_encoding_error(mesh.frames, versor::FrameEncoding::snorm16);
      const versor::CompactVertices compact = versor::compact_vertices(mesh);
      const versor::CompactEncodingError c = versor::measure_compact_error(mesh, compact);
      compact_bytes += compact.bytes_per_vertex() * mesh.vertex_count();
      float_bytes += versor::float_vertex_bytes(mesh) * mesh.vertex_count();
      compact_worst.max_normal_degrees =
          std::max(compact_worst.max_normal_degrees, c.max_normal_degrees);
      compact_worst.max_tangent_degrees =
          std::max(compact_worst.max_tangent_degrees, c.max_tangent_degrees);
      compact_worst.max_position_steps =
          std::max(compact_worst.max_position_steps, c.max_position_steps);
      compact_worst.max_uv_steps = std::max(compact_worst.max_uv_steps, c.max_uv_steps);
      compact_worst.max_weight = std::max(compact_worst.max_weight, c.max_weight);
      compact_worst.quaternion_sign_changes += c.quaternion_sign_changes;
      const auto& h = p.hemisphere;
      vertices_in += p.vertices_in, faces_in += p.faces_in, odd += h.odd_triangles;
      vertices_out += mesh.vertex_count(), faces_out += mesh.triangle_count();
      primitives.push_back({{"name", p.name},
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
                            {"frame_source", versor::frame_source_name(p.frames.source)},
                            {"flat_normals", p.frames.flat_normals},
                            {"degenerate_tangents", p.frames.degenerate_tangents},
                            {"handedness_splits", p.frames.handedness_splits},
                            {"max_normal_error_degrees", p.frames.max_normal_error_degrees},
                            {"max_tangent_error_degrees", p.frames.max_tangent_error_degrees},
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
                              {"wide_joints", compact.influences.wide_joints}}}});
    }
    std::printf(
        "%s: %zu primitives, %zu -> %zu vertices (%+.2f%%), %zu -> %zu faces (%+.3f%%), %zu odd "
        "triangles, %.0f triangles/s\n",
        input.c_str(), report.primitives.size(), vertices_in, vertices_out,
        vertices_in ? 100.0 * (double(vertices_out) / double(vertices_in) - 1.0) : 0.0, faces_in,
        faces_out, faces_in ? 100.0 * (double(faces_out) / double(faces_in) - 1.0) : 0.0, odd,
        double(faces_in) / seconds);
    const double compact_average =
        vertices_out ? double(compact_bytes) / double(vertices_out) : 0.0;
    const double float_average = vertices_out ? double(float_bytes) / double(vertices_out) : 0.0;
    std::printf(
        "compact vertex stream: %.1f bytes per vertex (float: %.1f); max error normal %.3f, "
        "tangent "
        "%.3f degrees, position %.2f and UV %.2f quantization steps, skin weight %.4f; %zu "
        "quaternion signs lost\n",
        compact_average, float_average, compact_worst.max_normal_degrees,
        compact_worst.max_tangent_degrees, compact_worst.max_position_steps,
        compact_worst.max_uv_steps, compact_worst.max_weight,
        compact_worst.quaternion_sign_changes);
    if (!output.empty()) std::printf("wrote %s\n", output.c_str());
    if (!gltf_output.empty()) std::printf("wrote %s\n", gltf_output.c_str());
    if (!stats_path.empty()) {
      const nlohmann::json stats = {
          {"input", input},
          {"sign_choice", options.choose_signs},
          {"hemisphere", options.hemisphere},
          {"seconds", seconds},
          {"frame_bytes_per_vertex",
           {{"float32", versor::frame_bytes_per_vertex(versor::FrameEncoding::float32)},
            {"snorm16", versor::frame_bytes_per_vertex(versor::FrameEncoding::snorm16)}}},
          {"compact_bytes_per_vertex", compact_average},
          {"float_bytes_per_vertex", float_average},
          {"mirrored_nodes", report.mirrored_nodes},
          {"primitives", primitives}};
      std::ofstream out(stats_path);
      out << stats.dump(2) << "\n";
      if (!out) throw versor::Error("cannot write " + stats_path);
    }
    return 0;
  });
}
