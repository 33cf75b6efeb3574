#include "versor/geometry/procedural_mesh.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "versor/error.h"

namespace versor {

namespace {

constexpr float kPi = glm::pi<float>();

// Central differences over st; evaluated slightly inside the domain so that a pole (where dP/ds
// vanishes) still gets the tangent direction of its column.
struct Derivatives {
  vec3 dp_ds, dp_dt;
  vec2 duv_ds, duv_dt;
};

Derivatives differentiate(const ParametricSurface& surface, vec2 st) {
  constexpr float h = 1e-3f;
  st = glm::clamp(st, vec2(2.0f * h), vec2(1.0f - 2.0f * h));
  const vec2 ds(h, 0.0f), dt(0.0f, h);
  return Derivatives{(surface.position(st + ds) - surface.position(st - ds)) / (2.0f * h),
                     (surface.position(st + dt) - surface.position(st - dt)) / (2.0f * h),
                     (surface.uv(st + ds) - surface.uv(st - ds)) / (2.0f * h),
                     (surface.uv(st + dt) - surface.uv(st - dt)) / (2.0f * h)};
}

}  // namespace

Mesh tessellate(const ParametricSurface& surface, uint32_t columns, uint32_t rows,
                std::string name) {
  assert(columns >= 1 && rows >= 1);
  Mesh mesh;
  mesh.name = std::move(name);
  for (uint32_t j = 0; j <= rows; ++j) {
    for (uint32_t i = 0; i <= columns; ++i) {
      const vec2 st(float(i) / float(columns), float(j) / float(rows));
      const Derivatives d = differentiate(surface, st);
      // [dP/du dP/dv] = [dP/ds dP/dt] * inverse(d(u, v) / d(s, t)).
      const float det = d.duv_ds.x * d.duv_dt.y - d.duv_dt.x * d.duv_ds.y;
      if (std::abs(det) < 1e-12f) {
        throw Error("procedural mesh '" + mesh.name + "': UV mapping is degenerate at st = (" +
                    std::to_string(st.x) + ", " + std::to_string(st.y) + ")");
      }
      const vec3 dp_du = (d.dp_ds * d.duv_dt.y - d.dp_dt * d.duv_ds.y) / det;
      const vec3 dp_dv = (d.dp_dt * d.duv_ds.x - d.dp_ds * d.duv_dt.x) / det;
      mesh.positions.push_back(surface.position(st));
      mesh.tangent_frames.push_back(tangent_frame_from_basis(dp_du, dp_dv, surface.normal(st)));
      // The reference frame, analytic and free of quaternions: N, T = dP/du made perpendicular,
      // and the sign that makes cross(N, T) * w point along dP/dv.
      const vec3 n = glm::normalize(surface.normal(st));
      const vec3 t = glm::normalize(dp_du - n * glm::dot(n, dp_du));
      mesh.reference_normals.push_back(n);
      mesh.reference_tangents.push_back(
          vec4(t, glm::dot(glm::cross(n, t), dp_dv) >= 0.0f ? 1.0f : -1.0f));
      mesh.uv_sets[0].push_back(surface.uv(st));
    }
  }
  const auto vertex = [&](uint32_t i, uint32_t j) { return j * (columns + 1) + i; };
  const auto add_triangle = [&](uint32_t a, uint32_t b, uint32_t c) {
    const vec3 pa = mesh.positions[a], pb = mesh.positions[b], pc = mesh.positions[c];
    const vec3 area = glm::cross(pb - pa, pc - pa);
    if (glm::length(area) < 1e-10f) return;  // collapsed at a pole
    const vec3 n = mesh.tangent_frames[a].normal() + mesh.tangent_frames[b].normal() +
                   mesh.tangent_frames[c].normal();
    if (glm::dot(area, n) >= 0.0f) {
      mesh.indices.insert(mesh.indices.end(), {a, b, c});
    } else {
      mesh.indices.insert(mesh.indices.end(), {a, c, b});
    }
  };
  for (uint32_t j = 0; j < rows; ++j) {
    for (uint32_t i = 0; i < columns; ++i) {
      add_triangle(vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1));
      add_triangle(vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1));
    }
  }
  return mesh;
}

Mesh uv_sphere(float radius, uint32_t segments, uint32_t rings, bool mirrored_uv) {
  // phi_start, phi_span: the longitude range of one half; mirrored halves run u backwards.
  const auto half = [&](float phi_start, bool reverse_u) {
    ParametricSurface s;
    const auto direction = [=](vec2 st) {
      const float phi = phi_start + st.x * kPi;
      const float theta = st.y * kPi;
      return vec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                  std::sin(theta) * std::sin(phi));
    };
    s.position = [=](vec2 st) { return radius * direction(st); };
    s.normal = direction;
    s.uv = [=](vec2 st) { return vec2(reverse_u ? 1.0f - st.x : st.x, st.y); };
    return tessellate(s, segments / 2, rings, "half");
  };
  Mesh mesh = half(0.0f, false);
  append(mesh, half(kPi, mirrored_uv));
  if (!mirrored_uv) {
    // Without mirroring the second half continues u from 1 to 2.
    std::vector<vec2>& uvs = mesh.uv_sets[0];
    for (size_t v = uvs.size() / 2; v < uvs.size(); ++v) uvs[v].x += 1.0f;
  }
  mesh.name = mirrored_uv ? "sphere (mirrored UVs)" : "sphere";
  return mesh;
}

Mesh torus(float major_radius, float minor_radius, uint32_t segments, uint32_t sides,
           float u_repeat, float v_repeat) {
  ParametricSurface s;
  const auto frame = [](vec2 st, vec3& ring, vec3& normal) {
    const float a = 2.0f * kPi * st.x, b = 2.0f * kPi * st.y;
    ring = vec3(std::cos(a), 0.0f, -std::sin(a));
    normal = std::cos(b) * ring + vec3(0.0f, std::sin(b), 0.0f);
  };
  s.position = [=](vec2 st) {
    vec3 ring, normal;
    frame(st, ring, normal);
    return major_radius * ring + minor_radius * normal;
  };
  s.normal = [=](vec2 st) {
    vec3 ring, normal;
    frame(st, ring, normal);
    return normal;
  };
  s.uv = [=](vec2 st) { return vec2(st.x * u_repeat, st.y * v_repeat); };
  Mesh mesh = tessellate(s, segments, sides, "torus");
  return mesh;
}

Mesh skinned_tube(float length, float radius, uint32_t rings, uint32_t sides, uint32_t bones) {
  ParametricSurface s;
  s.position = [=](vec2 st) {
    const float a = 2.0f * kPi * st.y;
    return vec3(st.x * length, radius * std::cos(a), radius * std::sin(a));
  };
  s.normal = [](vec2 st) {
    const float a = 2.0f * kPi * st.y;
    return vec3(0.0f, std::cos(a), std::sin(a));
  };
  s.uv = [](vec2 st) { return st; };
  Mesh mesh = tessellate(s, rings, sides, "skinned tube");
  const float spacing = length / float(bones);
  InfluenceSet& influences = mesh.influences[0];
  influences.joints.resize(mesh.vertex_count());
  influences.weights.resize(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const float x = mesh.positions[v].x;
    const int nearest = int(std::clamp(x / spacing - 0.5f, 0.0f, float(bones - 1)));
    u16vec4 joints(0);
    vec4 weights(0.0f);
    int k = 0;
    for (int b = nearest - 1; b <= nearest + 2 && k < 4; ++b) {
      if (b < 0 || b >= int(bones)) continue;
      const float w = 1.0f - std::abs(x - spacing * (float(b) + 0.5f)) / (2.0f * spacing);
      if (w <= 0.0f) continue;
      joints[k] = uint16_t(b);
      weights[k] = w;
      ++k;
    }
    const float sum = weights.x + weights.y + weights.z + weights.w;
    influences.joints[v] = joints;
    influences.weights[v] = sum > 0.0f ? weights / sum : vec4(1, 0, 0, 0);
  }
  return mesh;
}

Mesh ground_plane(float size, float uv_repeat) {
  ParametricSurface s;
  s.position = [=](vec2 st) { return vec3((st.x - 0.5f) * size, 0.0f, (0.5f - st.y) * size); };
  s.normal = [](vec2) { return vec3(0.0f, 1.0f, 0.0f); };
  s.uv = [=](vec2 st) { return st * uv_repeat; };
  return tessellate(s, 1, 1, "ground");
}

}  // namespace versor
