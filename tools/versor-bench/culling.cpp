#include "culling.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "measurements.h"
#include "versor/geometry/bounding_sphere.h"
#include "versor/scene/default_scene.h"
#include "versor/scene/gltf_import.h"
#include "versor/scene/grid_scene.h"
#include "versor/scene/view_culling.h"

namespace versor::bench {

namespace {

struct Times {
  double gpu = 0.0, record = 0.0;
};

// The median of `frames` frames of the renderer's scene with `view`, after one to warm up.
Times frame_times(Renderer& renderer, VkExtent2D size, const render::ViewOptions& view,
                  int frames) {
  choose(renderer, render::TangentPath::quat, render::LightingPath::forward, view);
  std::vector<double> g, r;
  for (int f = -1; f < frames; ++f) {
    renderer.render_image(size);
    const render::FrameTiming& t = renderer.last_frame_timing();
    if (f < 0) continue;
    note_frame(t);
    g.push_back(frame_time_ms(t));
    r.push_back(t.record_ms);
  }
  return {median(g), median(r)};
}

// The copies the camera drew in the last frame, in both occlusion phases (the culling counts).
uint32_t drawn_by_camera(Renderer& renderer) {
  uint32_t total = 0;
  for (const uint32_t view :
       {render::DrawBatches::kCameraView, render::DrawBatches::kCameraLateView})
    for (const uint32_t n : renderer.gpu_scene().batches().read_counts(renderer.context(), view))
      total += n;
  return total;
}

// The grid with only the copies in its camera's view: what drawing the visible ones alone costs.
Scene visible_only(const Scene& grid, float aspect) {
  Scene out = grid;
  out.instances.clear();
  const vec4 projection = grid.camera.projection_parameters(aspect);
  std::vector<Sphere> spheres;
  for (const Mesh& mesh : grid.meshes) spheres.push_back(bounding_sphere(mesh));
  for (const Instance& instance : grid.instances)
    if (sphere_in_view(grid.camera.camera_to_world, projection,
                       moved(instance.node_to_world, spheres[instance.mesh])))
      out.instances.push_back(instance);
  return out;
}

// A single frame, as a golden test or a screenshot draws it: the first of a scene just set,
// with the default options (occlusion from 256 copies, shadows as asked), of the n x n grid seen
// from inside and of a scene of just the copies in that view; the median of `runs` GPU times each.
void print_first_frames(Renderer& renderer, VkExtent2D size, const Scene& model, uint32_t n,
                        int runs) {
  Scene grid = make_grid_scene(model, n);
  view_grid_from_inside(grid);
  const Scene visible = visible_only(grid, float(size.width) / float(size.height));
  std::printf(
      "\nthe first frame of a %ux%u grid seen from inside (%zu copies, %zu in view) against the "
      "first frame of the copies in view alone, default options, median GPU time of %d runs\n\n"
      "| shadows | grid (ms) | in view only (ms) | grid / in view only |\n|---|---|---|---|\n",
      n, n, grid.instances.size(), visible.instances.size(), runs);
  for (const bool shadows : {false, true}) {
    renderer.options().shadows = ShadowSettings{};
    renderer.options().shadows.enabled = shadows;
    render::ViewOptions view;
    view.shadows = shadows;
    choose(renderer, render::TangentPath::quat, render::LightingPath::forward, view);
    std::vector<double> whole, part;
    for (int r = -1; r < runs; ++r) {  // one run first, to make the pipelines
      const Scene* scenes[] = {&grid, &visible};
      for (const Scene* scene : scenes) {
        renderer.set_scene(*scene);
        const double ms = frame_ms(renderer, size);
        if (r >= 0) (scene == &grid ? whole : part).push_back(ms);
      }
    }
    std::printf("| %s | %.2f | %.2f | %.2f |\n", shadows ? "on" : "off", median(whole),
                median(part), median(whole) / median(part));
  }
}

// One row of the table: the grid from inside or outside.
struct Row {
  bool inside = false;
  size_t seen = 0;     // copies in view
  uint32_t drawn = 0;  // drawn with occlusion
  Times on, frustum, off, visible;
};

// The grid's rows from inside and outside (the visible-only frames for the inside view, of a
// scene of just the copies in it, last: setting that scene replaces the grid).
std::vector<Row> measure_grid(Renderer& renderer, VkExtent2D size, Scene grid, int frames) {
  const float aspect = float(size.width) / float(size.height);
  render::ViewOptions on, frustum, off;
  on.shadows = frustum.shadows = off.shadows = false;
  on.occlusion_min_copies = 0;  // occlusion at every size, to see what it costs and saves
  frustum.occlusion = false;
  off.culling = false;
  // Drawing every instance one by one: lavapipe's command buffer for 10,000 direct draws
  // takes 3 GB, and its queue thread crashed (SIGSEGV) after such frames in two of three
  // runs, so grids beyond 1,024 copies are not drawn that way (docs/culling.md has the
  // 10,000-copy figures of the runs that got through).
  const bool too_large = grid.instances.size() > 2000;
  renderer.options().shadows = ShadowSettings{};
  renderer.set_scene(std::move(grid));
  std::vector<Row> rows;
  Scene visible;
  for (const bool inside : {true, false}) {
    Scene& scene = renderer.scene();  // moving the camera needs no upload
    if (inside)
      view_grid_from_inside(scene);
    else
      view_grid_from_outside(scene);
    Row row;
    row.inside = inside;
    row.seen = count_in_view(scene, aspect);
    if (inside) visible = visible_only(scene, aspect);
    row.on = frame_times(renderer, size, on, frames);
    row.drawn = drawn_by_camera(renderer);
    row.frustum = frame_times(renderer, size, frustum, frames);
    if (!too_large) row.off = frame_times(renderer, size, off, frames);
    rows.push_back(row);
  }
  renderer.set_scene(std::move(visible));
  rows.front().visible = frame_times(renderer, size, frustum, frames);
  return rows;
}

void print_row(const Row& row, size_t instances) {
  const Times &a = row.on, &f = row.frustum, &b = row.off, &c = row.visible;
  const bool too_large = instances > 2000;
  // A culled copy's cost (what the inside frame costs over drawing the visible ones, per
  // culled copy) against a drawn one's (the visible-only frame per copy in it).
  const double culled_share =
      row.inside && row.seen > 0 && instances > row.seen
          ? ((a.gpu - c.gpu) / double(instances - row.seen)) / (c.gpu / double(row.seen))
          : 0.0;
  char visible_ms[32] = "-", ratio[32] = "-", frustum_ratio[32] = "-", share[32] = "-";
  if (row.inside) {
    std::snprintf(visible_ms, sizeof visible_ms, "%.2f", c.gpu);
    std::snprintf(ratio, sizeof ratio, "%.2f", a.gpu / c.gpu);
    std::snprintf(frustum_ratio, sizeof frustum_ratio, "%.2f", f.gpu / c.gpu);
    std::snprintf(share, sizeof share, "%.2f%%", 100.0 * culled_share);
  }
  char off_ms[32] = "not run", off_record[32] = "not run";
  if (!too_large) {
    std::snprintf(off_ms, sizeof off_ms, "%.2f", b.gpu);
    std::snprintf(off_record, sizeof off_record, "%.3f", b.record);
  }
  std::printf("| %zu | %s | %zu | %u | %.2f | %.2f | %s | %s | %s | %s | %s | %.3f | %s |\n",
              instances, row.inside ? "inside" : "outside", row.seen, row.drawn, a.gpu, f.gpu,
              off_ms, visible_ms, ratio, frustum_ratio, share, a.record, off_record);
  std::fflush(stdout);  // a long run shows each row as it comes
}

}  // namespace

int run_culling(Renderer& renderer, const std::filesystem::path& assets, VkExtent2D size,
                int frames, bool short_run) {
  const std::filesystem::path avocado = assets / "Avocado/Avocado.gltf";
  Scene model;
  if (std::filesystem::exists(avocado)) {
    model = import_gltf(avocado);
  } else {
    model = make_default_scene();
    model.instances.resize(2);  // the sphere and the torus, without the ground
  }
  std::printf(
      "grids of %s, %ux%u on %s, forward, no shadows, median of %d frames; culling on the GPU "
      "on (frustum and occlusion), frustum only and off; visible only: a scene of just the copies "
      "in view, each drawn; a culled copy's cost: the inside frame over the visible-only one, per "
      "culled copy, against the visible-only frame per drawn copy\n\n"
      "| instances | view | in view | drawn with occlusion | GPU on (ms) | GPU frustum only (ms) | "
      "GPU off (ms) | GPU visible only (ms) | on / visible only | frustum only / visible only | a "
      "culled copy's cost | recording on (ms) | recording off (ms) |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
      model.name.c_str(), size.width, size.height, renderer.context().device_description().c_str(),
      frames);
  const std::vector<uint32_t> sides =
      short_run ? std::vector<uint32_t>{4} : std::vector<uint32_t>{10, 32, 100, 317};
  for (const uint32_t n : sides) {
    Scene grid = make_grid_scene(model, n);
    const size_t instances = grid.instances.size();
    for (const Row& row : measure_grid(renderer, size, std::move(grid), frames))
      print_row(row, instances);
  }
  print_first_frames(renderer, size, model, short_run ? 4 : 100, short_run ? 1 : 3);
  return 0;
}

}  // namespace versor::bench
