// The texture coordinate a pixel shows, found from the geometry alone: every front-facing
// triangle of an instance projected through the scene's camera, and at a grid of pixel centres
// inside it (away from its edges) the perspective-correct interpolation of its corners' UVs. The
// oracle of the texture tests: what the GPU samples there is checked against what the CPU reads
// from the decoded image at that coordinate. Triangles are not depth-sorted, so it suits
// instances that do not overlap on screen.
#pragma once

#include <cstdint>
#include <vector>

#include "versor/scene/scene.h"

namespace versor::test {

// visit(x, y, uv) for each pixel; `step`: the grid spacing in pixels.
template <class Visit>
void for_each_textured_pixel(const Scene& scene, uint32_t width, uint32_t height,
                             const Instance& instance, const std::vector<vec2>& uvs, uint32_t step,
                             Visit visit) {
  const vec4 p = scene.camera.perspective(float(width) / float(height)).shader_parameters();
  const Mesh& mesh = scene.meshes[instance.mesh];
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    vec2 screen[3];
    float inverse_depth[3];
    for (int k = 0; k < 3; ++k) {
      const vec3 world = instance.node_to_world.apply_point(mesh.positions[mesh.indices[t + k]]);
      const vec3 c = scene.camera.camera_to_world.apply_inverse_point(world);
      const vec2 ndc(p.x * c.x / -c.z, -p.y * c.y / -c.z);
      screen[k] = (ndc * 0.5f + 0.5f) * vec2(width, height);
      inverse_depth[k] = 1.0f / -c.z;
    }
    // Counter-clockwise (glTF's front faces) seen from the camera is clockwise on the screen,
    // whose y runs down: a negative area.
    const float area = (screen[1].x - screen[0].x) * (screen[2].y - screen[0].y) -
                       (screen[2].x - screen[0].x) * (screen[1].y - screen[0].y);
    if (area > -1.0f) continue;
    for (uint32_t y = step / 2; y < height; y += step) {
      for (uint32_t x = step / 2; x < width; x += step) {
        const vec2 q(float(x) + 0.5f, float(y) + 0.5f);
        float b[3];
        for (int k = 0; k < 3; ++k) {
          const vec2 a = screen[(k + 1) % 3], c = screen[(k + 2) % 3];
          b[k] = ((c.x - a.x) * (q.y - a.y) - (q.x - a.x) * (c.y - a.y)) / area;
        }
        if (b[0] < 0.02f || b[1] < 0.02f || b[2] < 0.02f) continue;
        vec2 uv(0.0f);
        float w = 0.0f;
        for (int k = 0; k < 3; ++k) {
          uv += b[k] * inverse_depth[k] * uvs[mesh.indices[t + k]];
          w += b[k] * inverse_depth[k];
        }
        visit(x, y, uv / w);
      }
    }
  }
}

}  // namespace versor::test
