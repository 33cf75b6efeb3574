#include "versor/scene/grid_scene.h"

#include <cmath>
#include <string>

#include "shared/random.h"
#include "versor/error.h"
#include "versor/scene/framing.h"

namespace versor {

namespace {

// The grid's half width and the height of its copies, from its bounds.
struct GridSize {
  vec3 centre;
  float half_width;
  float height;
};

GridSize grid_size(const Scene& grid) {
  const Bounds b = world_bounds(grid);
  return {0.5f * (b.min + b.max), 0.5f * std::max(b.max.x - b.min.x, b.max.z - b.min.z),
          b.max.y - b.min.y};
}

}  // namespace

Scene make_grid_scene(const Scene& model, uint32_t n) {
  if (n == 0) throw Error("a grid of scene '" + model.name + "' needs at least 1 x 1 copies");
  Scene grid = model;
  grid.name = model.name + " grid " + std::to_string(n) + "x" + std::to_string(n);
  grid.instances.clear();
  grid.points_and_lines.clear();
  grid.skins.clear();
  grid.animations.clear();
  grid.nodes.clear();
  std::vector<const Instance*> rigid;
  for (const Instance& instance : model.instances)
    if (instance.skin < 0) rigid.push_back(&instance);
  if (rigid.empty())
    throw Error("scene '" + model.name + "' has no rigid instance to make a grid of");
  const Bounds b = world_bounds(model);
  const float spacing = 1.5f * std::max(std::max(b.max.x - b.min.x, b.max.z - b.min.z), 1e-6f);
  const vec3 centre = 0.5f * (b.min + b.max);
  for (uint32_t i = 0; i < n; ++i)
    for (uint32_t j = 0; j < n; ++j) {
      const float turn = 6.28318531f * shader::random_unit(shader::random_bits(7u, i * n + j, 0u));
      Spatial cell;
      cell.rotation = glm::angleAxis(turn, vec3(0.0f, 1.0f, 0.0f));
      // Each copy turned about the model's own centre, then put on its cell.
      const vec3 offset((float(i) - 0.5f * float(n - 1)) * spacing, 0.0f,
                        (float(j) - 0.5f * float(n - 1)) * spacing);
      cell.position = offset + vec3(centre.x, 0.0f, centre.z) -
                      cell.apply_vector(vec3(centre.x, 0.0f, centre.z));
      for (const Instance* source : rigid) {
        Instance copy = *source;
        copy.node = -1;
        copy.node_to_world = combine(cell, source->node_to_world);
        copy.name = source->name + " (" + std::to_string(i) + ", " + std::to_string(j) + ")";
        grid.instances.push_back(std::move(copy));
      }
    }
  view_grid_from_outside(grid);
  return grid;
}

void view_grid_from_inside(Scene& grid, float turn) {
  const GridSize g = grid_size(grid);
  const vec3 eye = g.centre + vec3(0.0f, 0.25f * g.height, 0.0f);
  const vec3 ahead(std::cos(turn), 0.0f, -std::sin(turn));
  grid.camera.orthographic = false;
  grid.camera.camera_to_world = look_at(eye, eye + ahead - vec3(0.0f, 0.05f, 0.0f));
  grid.camera.near_plane = 0.01f * g.half_width;
}

void view_grid_from_outside(Scene& grid) {
  fit_camera_to_scene(grid);
}

}  // namespace versor
