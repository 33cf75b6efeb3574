// KHR_materials_transmission and _volume against a closed form: a transmissive slab in front of
// an unlit backdrop of one colour filling the view, lit by a uniform environment and no light.
// Every refracted ray, sharp or blurred, then reads the backdrop's colour, so each pixel of the
// slab is the environment's specular reflection plus (1 - the split-sum Fresnel) x backdrop x
// base colour x attenuation colour^(thickness / attenuation distance) (tests/support/gltf_brdf.h),
// in all four pipelines, and with the PBR Neutral curve too (the copy of the picture is mapped
// back to linear light). Removed transmission leaves the slab a lit opaque surface: the pixels
// change.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "gltf_brdf.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "srgb.h"
#include "versor/geometry/procedural_mesh.h"
#include "versor/math/tone_mapping.h"
#include "versor/render/frame/offscreen_renderer.h"
#include "versor/render/resources/environment.h"
#include "versor/scene/camera.h"

namespace versor::render {
namespace {

using TransmissionTest = test::GpuTest;

constexpr uint32_t kSize = 97;
const vec3 kSky(0.35f, 0.45f, 0.6f);
const vec3 kBackdrop(0.2f, 0.6f, 0.3f);

// A square slab of `slab` facing the camera at the origin, the backdrop 3 behind it.
Scene slab_scene(const Material& slab) {
  Scene scene;
  scene.name = "transmissive slab";
  scene.shading = ShadingModel::pbr;
  const quat facing = glm::angleAxis(glm::radians(90.0f), vec3(1.0f, 0.0f, 0.0f));
  scene.meshes.push_back(ground_plane(2.0f, 1.0f));
  scene.meshes.push_back(ground_plane(40.0f, 1.0f));
  Material backdrop;
  backdrop.name = "backdrop";
  backdrop.base_color = kBackdrop;
  backdrop.unlit = true;
  scene.materials = {slab, backdrop};
  scene.instances.push_back(Instance{"slab", 0, 0, Spatial{facing, vec3(0.0f), 1.0f}});
  scene.instances.push_back(Instance{"backdrop", 1, 1, Spatial{facing, vec3(0.0f, 0.0f, -3.0f), 1.0f}});
  scene.camera.fov_y = glm::radians(40.0f);
  scene.camera.camera_to_world = look_at(vec3(0.0f, 0.0f, 4.0f), vec3(0.0f));
  scene.light.color = vec3(0.0f);
  scene.ambient = vec3(0.0f);
  return scene;
}

// The slab's linear colour towards the eye at `p` (its normal +z), as the extensions define it.
vec3 expected(const Material& m, vec3 p, vec3 eye) {
  const vec3 n(0.0f, 0.0f, 1.0f);
  const vec3 v = glm::normalize(eye - p);
  const float n_dot_v = glm::dot(n, v);
  const glm::vec2 ab = test::split_sum(n_dot_v, m.roughness);
  const float r = (m.dielectric.ior - 1.0f) / (m.dielectric.ior + 1.0f);
  const float f0 = r * r;
  const vec3 reflectance(f0 * ab.x + ab.y);
  // The refracted ray's length is the thickness (the ray is normalized, then scaled).
  vec3 through = kBackdrop * m.base_color;
  if (m.volume.attenuation_distance > 0.0f)
    through *= glm::pow(m.volume.attenuation_color,
                        vec3(m.volume.thickness / m.volume.attenuation_distance));
  return kSky * reflectance + (1.0f - reflectance) * through;
}

vec3 slab_point(const Scene& scene, uint32_t x, uint32_t y) {
  const vec4 p = scene.camera.perspective(1.0f).shader_parameters();
  const float ndc_x = (float(x) + 0.5f) / float(kSize) * 2.0f - 1.0f;
  const float ndc_y = (float(y) + 0.5f) / float(kSize) * 2.0f - 1.0f;
  const vec3 ray = glm::normalize(vec3(ndc_x / p.x, -ndc_y / p.y, -1.0f));
  const vec3 eye = scene.camera.camera_to_world.position;
  return eye + ray * (-eye.z / ray.z);  // the plane z = 0
}

TEST_F(TransmissionTest, SlabOverABackdropMatchesTheClosedForm) {
  const auto environment = std::make_shared<const Environment>(context(), uniform_environment(kSky));
  struct Case {
    const char* name;
    float roughness, thickness, distance;
    vec3 attenuation;
    ToneMapping curve;
  };
  const Case cases[] = {{"thin and smooth", 0.0f, 0.0f, 0.0f, vec3(1.0f), ToneMapping::linear},
                        {"a volume that absorbs", 0.0f, 0.5f, 1.0f, vec3(0.1f, 0.5f, 0.9f), ToneMapping::linear},
                        {"rough, thick, far", 0.4f, 1.0f, 2.0f, vec3(0.3f, 0.8f, 0.6f), ToneMapping::linear},
                        {"under PBR Neutral", 0.2f, 0.5f, 1.0f, vec3(0.1f, 0.5f, 0.9f), ToneMapping::neutral}};
  const std::pair<uint32_t, uint32_t> pixels[] = {{48, 48}, {40, 44}, {56, 52}, {44, 56}, {52, 40}};
  OffscreenRenderer renderer(context(), {kSize, kSize});
  float worst = 0.0f;
  for (const Case& k : cases) {
    Material slab;
    slab.name = k.name;
    slab.base_color = vec3(0.9f, 0.7f, 0.5f);
    slab.metallic = 0.0f;
    slab.roughness = k.roughness;
    slab.transmission.factor = 1.0f;
    slab.volume.thickness = k.thickness;
    slab.volume.attenuation_distance = k.distance;
    slab.volume.attenuation_color = k.attenuation;
    Scene scene = slab_scene(slab);
    Scene opaque = scene;
    opaque.materials[0].transmission.factor = 0.0f;
    GpuScene gpu(context(), scene, environment), gpu_opaque(context(), opaque, environment);
    ViewOptions view;
    view.tone_mapping = k.curve;
    for (auto [kind, path] : test::kAllPipelines) {
      const gpu::RgbaImage image = renderer.render(gpu, scene, nullptr, kind, path, {}, view);
      const gpu::RgbaImage without = renderer.render(gpu_opaque, opaque, nullptr, kind, path, {}, view);
      float changed = 0.0f;
      for (auto [x, y] : pixels) {
        const vec3 want = tone_map(expected(slab, slab_point(scene, x, y), scene.camera.camera_to_world.position),
                                   0.0f, k.curve);
        for (int c = 0; c < 3; ++c) {
          const float difference = std::abs(float(image.pixel(x, y)[c]) - test::srgb_255(want[c]));
          worst = std::max(worst, difference);
          changed = std::max(changed, std::abs(float(without.pixel(x, y)[c]) - test::srgb_255(want[c])));
          EXPECT_LE(difference, 2.0f) << k.name << " " << to_string(kind) << " " << to_string(path)
                                      << " pixel " << x << "," << y << " channel " << c << ": "
                                      << int(image.pixel(x, y)[c]) << " against " << test::srgb_255(want[c]);
        }
      }
      EXPECT_GT(changed, 10.0f) << k.name << " " << to_string(kind) << " " << to_string(path)
                                << ": without transmission the slab must look otherwise";
    }
  }
  std::printf("worst difference from the closed form: %.2f/255\n", double(worst));
}

}  // namespace
}  // namespace versor::render
