#include "versor/scene/shadow_views.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include "shared/shadow.h"

namespace versor {

namespace {

constexpr float kHalfSqrt2 = 0.70710678118654752f;

// The rotation that turns a view's -z axis to `direction` (unit).
quat looking_along(const vec3& direction) {
  const vec3 from(0.0f, 0.0f, -1.0f);
  const float c = glm::dot(from, direction);
  if (c < -0.999999f) return quat(0.0f, 1.0f, 0.0f, 0.0f);  // straight back: half a turn about x
  const vec3 axis = glm::cross(from, direction);
  return glm::normalize(quat(1.0f + c, axis.x, axis.y, axis.z));
}

std::array<vec3, 8> corners(const Bounds& b) {
  std::array<vec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[size_t(i)] =
        vec3(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y, i & 4 ? b.max.z : b.min.z);
  return c;
}

// The practical split scheme: between the logarithmic and the uniform split of [near, far].
std::vector<float> cascade_splits(float near_plane, float far_plane, uint32_t count) {
  constexpr float kLogarithmicShare = 0.6f;
  std::vector<float> splits(count + 1);
  for (uint32_t i = 0; i <= count; ++i) {
    const float f = float(i) / float(count);
    const float logarithmic = near_plane * std::pow(far_plane / near_plane, f);
    const float uniform = near_plane + (far_plane - near_plane) * f;
    splits[i] = kLogarithmicShare * logarithmic + (1.0f - kLogarithmicShare) * uniform;
  }
  return splits;
}

struct Sphere {
  vec3 centre;  // camera space
  float radius;
};

// The smallest sphere around the camera's view slice between distances a and b, centred on the
// view axis: it depends on the slice and the lens only, so it keeps its size as the camera turns
// (the first half of stable cascades; texel snapping is the second).
Sphere slice_sphere(const Camera& camera, float aspect, float a, float b) {
  if (camera.orthographic) {
    const float hh = camera.half_height, hw = camera.half_height * aspect;
    return {vec3(0.0f, 0.0f, -0.5f * (a + b)),
            std::sqrt(hw * hw + hh * hh + 0.25f * (b - a) * (b - a))};
  }
  const float t = std::tan(0.5f * camera.fov_y);
  const float k2 = t * t * (1.0f + aspect * aspect);  // corner's squared offset per distance
  const float c = std::min(b, 0.5f * (a + b) * (1.0f + k2));
  return {vec3(0.0f, 0.0f, -c), std::sqrt(b * b * k2 + (b - c) * (b - c))};
}

}  // namespace

std::span<const quat, 6> shadow_cube_rotations() {
  // glm::quat(w, x, y, z). Each turns the view's -z onto the face's axis.
  static const std::array<quat, 6> faces{
      quat(kHalfSqrt2, 0.0f, -kHalfSqrt2, 0.0f),  // +x: -90 degrees about y
      quat(kHalfSqrt2, 0.0f, kHalfSqrt2, 0.0f),   // -x: +90 degrees about y
      quat(kHalfSqrt2, kHalfSqrt2, 0.0f, 0.0f),   // +y: +90 degrees about x
      quat(kHalfSqrt2, -kHalfSqrt2, 0.0f, 0.0f),  // -y: -90 degrees about x
      quat(0.0f, 0.0f, 1.0f, 0.0f),               // +z: 180 degrees about y
      quat(1.0f, 0.0f, 0.0f, 0.0f)};              // -z: the identity
  return std::span<const quat, 6>(faces);
}

uint32_t shadow_cube_face(const vec3& d) {
  const vec3 a = glm::abs(d);
  if (a.x >= a.y && a.x >= a.z) return d.x >= 0.0f ? 0u : 1u;
  if (a.y >= a.z) return d.y >= 0.0f ? 2u : 3u;
  return d.z >= 0.0f ? 4u : 5u;
}

ShadowPlan plan_shadows(std::span<const PunctualLight> lights, std::span<const bool> casts,
                        const Camera& camera, float aspect, const Bounds& scene_bounds,
                        const ShadowSettings& settings) {
  assert(settings.tile_size > 0 && settings.atlas_size % settings.tile_size == 0);
  assert(settings.cascades >= 1 && settings.cascades <= 4);
  ShadowPlan plan;
  const uint32_t per_side = settings.atlas_size / settings.tile_size;
  plan.tiles = std::min<uint32_t>(per_side * per_side, VERSOR_MAX_SHADOW_VIEWS);
  plan.first_view.assign(lights.size(), 0);
  plan.view_count.assign(lights.size(), 0);
  const float tile = float(settings.tile_size);
  const std::array<vec3, 8> scene_corners = corners(scene_bounds);
  const float diagonal = std::max(glm::length(scene_bounds.max - scene_bounds.min), 1e-4f);
  const float near_plane = 0.002f * diagonal;  // reverse-Z keeps precision with a small near

  for (size_t i = 0; i < lights.size(); ++i) {
    if (!settings.enabled.value_or(true) || i >= casts.size() || !casts[i]) continue;
    const PunctualLight& light = lights[i];
    const uint32_t needed = light.type == LightType::directional ? settings.cascades
                            : light.type == LightType::point     ? 6u
                                                                 : 1u;
    if (uint32_t(plan.views.size()) + needed > plan.tiles) {
      ++plan.lights_over_budget;
      continue;
    }
    plan.first_view[i] = uint32_t(plan.views.size());
    plan.view_count[i] = needed;
    const auto add = [&](ShadowView view) {
      view.light = uint32_t(i);
      view.tile = uint32_t(plan.views.size());
      plan.views.push_back(view);
    };
    if (light.type == LightType::point) {
      for (const quat& face : shadow_cube_rotations()) {
        add({ShadowViewKind::perspective, 0, Spatial{face, light.position, 1.0f},
             Perspective{0.5f * glm::pi<float>(), 1.0f, near_plane}.shader_parameters(), 0,
             2.0f / tile});
      }
    } else if (light.type == LightType::spot) {
      // The cone and a little more, so that PCF at its rim still finds texels; glTF allows
      // outer cones up to 90 degrees, which a perspective view cannot hold.
      const float fov = std::min(2.0f * light.outer_cone + 0.05f, 2.6f);
      add({ShadowViewKind::perspective, 0,
           Spatial{looking_along(glm::normalize(light.direction)), light.position, 1.0f},
           Perspective{fov, 1.0f, near_plane}.shader_parameters(), 0,
           2.0f * std::tan(0.5f * fov) / tile});
    } else {
      const vec3 shine = glm::normalize(light.direction);
      const quat rotation = looking_along(shine);
      // As far as the scene reaches from the camera, whichever way it looks, rounded up to a
      // quarter octave: the cascades keep their sizes as the camera turns, and change them only
      // at steps as it travels.
      float far_distance = settings.max_distance;
      if (!(far_distance > 0.0f)) {
        const vec3 centre = 0.5f * (scene_bounds.min + scene_bounds.max);
        const float reach = glm::length(camera.camera_to_world.position - centre) + 0.5f * diagonal;
        far_distance = std::exp2(std::ceil(4.0f * std::log2(reach)) / 4.0f);
      }
      const float first = camera.orthographic ? std::max(camera.near_plane, 0.0f)
                                              : std::max(camera.near_plane, 1e-4f);
      far_distance = std::max(far_distance, 2.0f * first + 1e-3f);
      const std::vector<float> splits =
          cascade_splits(std::max(first, 1e-4f), far_distance, settings.cascades);
      for (uint32_t c = 0; c < settings.cascades; ++c) {
        const Sphere s = slice_sphere(camera, aspect, splits[c], splits[c + 1]);
        const float texel = 2.0f * s.radius / tile;
        // Snapped to whole texels in the light's view plane: the camera's moves do not make the
        // shadow's edges crawl.
        vec3 centre = glm::inverse(rotation) * camera.camera_to_world.apply_point(s.centre);
        centre.x = std::round(centre.x / texel) * texel;
        centre.y = std::round(centre.y / texel) * texel;
        const vec3 world_centre = rotation * centre;
        // Back along the light far enough to take in every caster of the scene.
        float back = s.radius;
        for (const vec3& corner : scene_corners)
          back = std::max(back, glm::dot(corner - world_centre, -shine));
        back += texel;
        add({ShadowViewKind::cascade, 0, Spatial{rotation, world_centre - shine * back, 1.0f},
             Orthographic{s.radius, 1.0f, 0.0f, back + s.radius}.shader_parameters(), 0, texel,
             splits[c + 1], 0.1f * (splits[c + 1] - splits[c])});
      }
    }
  }
  return plan;
}

}  // namespace versor
