#include "versor/render/resources/view_uniforms.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "shared/spatial.h"

namespace versor::render {

static_assert(uint32_t(ToneMapping::linear) == VERSOR_TONE_MAPPING_LINEAR &&
                  uint32_t(ToneMapping::neutral) == VERSOR_TONE_MAPPING_NEUTRAL &&
                  uint32_t(ToneMapping::aces) == VERSOR_TONE_MAPPING_ACES,
              "ToneMapping names the shaders' curves");

glm::mat4 projection_matrix(const vec4& p) {
  glm::mat4 m(0.0f);
  m[0][0] = p.x;
  m[1][1] = -p.y;
  if (p.w > 0.0f) {
    m[2][2] = p.z;
    m[3][2] = p.w;
    m[3][3] = 1.0f;
  } else {
    m[2][3] = -1.0f;
    m[3][2] = p.z;
  }
  return m;
}

shader::GpuSpatial to_gpu(const Spatial& s) {
  return shader::GpuSpatial{to_vec4(s.rotation), vec4(s.position, s.scale)};
}

PunctualLight default_light(const Scene& scene) {
  PunctualLight rig;
  rig.type = LightType::directional;
  rig.direction = -glm::normalize(scene.light.direction_to_light);
  rig.color = scene.light.color;
  rig.casts_shadows = scene.light.casts_shadows;
  return rig;
}

std::vector<PunctualLight> view_lights(const Scene& scene) {
  return scene.lights.empty() ? std::vector<PunctualLight>{default_light(scene)} : scene.lights;
}

vec4 light_sphere(const PunctualLight& light, const Spatial& camera_to_world) {
  if (light.type == LightType::directional || !(light.range > 0.0f))
    return vec4(0.0f, 0.0f, 0.0f, -1.0f);
  return vec4(camera_to_world.apply_inverse_point(light.position),
              light.range / camera_to_world.scale);
}

shader::GpuLight to_gpu(const PunctualLight& l) {
  const float type = l.type == LightType::directional ? float(VERSOR_LIGHT_DIRECTIONAL)
                     : l.type == LightType::spot      ? float(VERSOR_LIGHT_SPOT)
                                                      : float(VERSOR_LIGHT_POINT);
  return shader::GpuLight{vec4(l.position, type), vec4(glm::normalize(l.direction), l.range),
                          vec4(l.color * l.intensity, 0.0f),
                          vec4(std::cos(l.inner_cone), std::cos(l.outer_cone), 0.0f, 0.0f)};
}

glm::mat4 model_matrix(const Spatial& s) {
  return glm::translate(glm::mat4(1.0f), s.position) * glm::mat4_cast(s.rotation) *
         glm::scale(glm::mat4(1.0f), vec3(s.scale));
}

shader::GpuView view_uniform(const Scene& scene, VkExtent2D extent, const ViewOptions& options,
                             const shader::GpuLight* lights, uint32_t light_count) {
  const float aspect = float(extent.width) / float(extent.height);
  shader::GpuView view{};
  view.camera.camera_to_world = to_gpu(scene.camera.camera_to_world);
  view.camera.projection = scene.camera.projection_parameters(aspect);
  const glm::mat4 world_to_camera = glm::inverse(model_matrix(scene.camera.camera_to_world));
  view.view_projection =
      projection_matrix(scene.camera.projection_parameters(aspect)) * world_to_camera;
  view.inverse_view_projection = glm::inverse(view.view_projection);
  // A point for a perspective camera; for an orthographic one the direction back along the view,
  // which every surface sees the eye in (toward_eye() in lighting.glsl).
  view.eye = scene.camera.orthographic
                 ? vec4(scene.camera.camera_to_world.apply_direction(vec3(0, 0, 1)), 0.0f)
                 : vec4(scene.camera.camera_to_world.position, 1.0f);
  view.ambient = vec4(scene.ambient, 0.0f);
  view.background = vec4(options.background, 1.0f);
  const uint32_t per_vertex = std::min<uint32_t>(light_count, VERSOR_FORWARD_MAX_LIGHTS);
  for (uint32_t i = 0; i < per_vertex; ++i) view.lights[i] = lights[i];
  view.counts = glm::uvec4(per_vertex, light_count, extent.width, extent.height);
  const bool pbr = options.shading.value_or(scene.shading) == ShadingModel::pbr;
  view.shading =
      glm::uvec4(pbr ? VERSOR_SHADING_PBR : VERSOR_SHADING_PHONG,
                 options.environment_light ? 1u : 0u, 0u, options.environment_background ? 1u : 0u);
  view.exposure = vec4(std::exp2(options.exposure_ev), 0.0f, 0.0f, 0.0f);
  view.tone_mapping = glm::uvec4(uint32_t(options.tone_mapping), 0u, 0u, 0u);
  return view;
}

}  // namespace versor::render
