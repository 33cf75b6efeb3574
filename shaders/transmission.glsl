// KHR_materials_transmission, _volume and _dispersion, as the Khronos Sample Viewer draws them:
// the light behind a transmissive surface is the opaque scene's picture (transmission_source,
// TransmissionSource) read where the refracted ray leaves the volume (thickness along the
// refracted direction, scaled with the instance; a thin wall without volume), at a blurrier level
// the rougher the surface and the stronger its ior, absorbed towards the attenuation colour over
// the distance travelled, times the base colour and what the Fresnel at the eye does not
// reflect. With dispersion each colour channel refracts by its own ior. Lights behind the surface
// shine through it along the mirrored light direction (brdf.glsl's transmission lobe, which the
// shading's per-light sum adds). The picture holds tone-mapped colours: they are mapped back to
// linear light first (inverse_tone_map). Only the blend pass's shaders include this: the other
// passes draw no transmissive surface.
//
// The includer declares the draw bindings (transmission_source, brdf_table, view) and, for the
// reference path, VERSOR_MATRIX_PROJECTION (positions to the screen by the view-projection
// matrix; otherwise by the camera spatial and projection numbers).
#ifndef VERSOR_TRANSMISSION_GLSL
#define VERSOR_TRANSMISSION_GLSL

#include "shading.glsl"
#include "tone_mapping.glsl"
#ifndef VERSOR_MATRIX_PROJECTION
#include "quat.glsl"
#endif

// Where a world position lands in the picture, in texture coordinates.
vec2 screen_uv(vec3 world) {
#ifdef VERSOR_MATRIX_PROJECTION
  vec4 clip = view.view_projection * vec4(world, 1.0);
#else
  vec4 clip = project_view(trans_inv(world, view.camera.camera_to_world), view.camera.projection);
#endif
  return clip.xy / clip.w * 0.5 + 0.5;
}

// The refracted ray through the volume, from the surface point to where it leaves.
vec3 volume_ray(vec3 n, vec3 v, float thickness, float ior) {
  return normalize(refract(-v, n, 1.0 / ior)) * thickness;
}

// The opaque scene's light arriving along a refracted ray leaving at `exit`, as linear radiance.
vec3 picture_light(vec3 exit, float roughness, float ior) {
  float lod = log2(float(textureSize(transmission_source, 0).x)) * transmission_roughness(roughness, ior);
  vec3 picture = textureLod(transmission_source, screen_uv(exit), lod).rgb;
  return inverse_tone_map(picture, view.exposure.x, view.tone_mapping.x);
}

// Beer's law: attenuation colour to the power distance / attenuation distance (0: none).
vec3 volume_attenuation(vec3 light, float distance, vec3 color, float attenuation_distance) {
  return attenuation_distance > 0.0 ? light * pow(color, vec3(distance / attenuation_distance)) : light;
}

// The light the surface transmits towards v from the opaque scene behind it: `f0`, `f90` its
// reflectance, `thickness` in world units, n and v unit world vectors at `world`.
vec3 transmitted_light(vec3 base_color, float roughness, vec3 f0, vec3 f90, float ior, float thickness,
                       vec3 attenuation_color, float attenuation_distance, float dispersion, vec3 n, vec3 v,
                       vec3 world) {
  vec3 light;
  float travelled;
  if (dispersion > 0.0) {
    // Each channel along its own ray: ior spread by (ior - 1) 0.025 x dispersion either side.
    float spread = (ior - 1.0) * 0.025 * dispersion;
    vec3 iors = vec3(ior - spread, ior, ior + spread);
    for (int c = 0; c < 3; ++c) {
      vec3 ray = volume_ray(n, v, thickness, iors[c]);
      light[c] = picture_light(world + ray, roughness, iors[c])[c];
      travelled = length(ray);
    }
  } else {
    vec3 ray = volume_ray(n, v, thickness, ior);
    light = picture_light(world + ray, roughness, ior);
    travelled = length(ray);
  }
  light = volume_attenuation(light, travelled, attenuation_color, attenuation_distance);
  vec2 ab = texture(brdf_table, vec2(clamp(dot(n, v), 1e-4, 1.0), roughness)).rg;
  return (1.0 - (f0 * ab.x + f90 * ab.y)) * light * base_color;
}

// What transmission changes of the light from everywhere (add it to shade_ambient's): the share of
// the diffuse light that passes through instead, the opaque scene's light behind the surface
// through the volume (transmitted_light), under the sheen and the clearcoat as the diffuse light
// was. Unit world n and v at `world`; zero for an opaque material.
vec3 ambient_transmission(GpuView view, ShadingInputs s, vec3 n, vec3 v, vec3 world) {
  if (s.transmission <= 0.0 || view.shading.x != VERSOR_SHADING_PBR) return vec3(0.0);
  vec3 diffuse = view.shading.y != 0u ? mix(s.base_color, vec3(0.0), s.metallic) * environment_irradiance(n) / kPi
                                      : s.base_color * view.ambient.rgb;
  vec3 f0, f90;
  base_reflectance(s.base_color, s.metallic, s.dielectric_f0, s.specular_weight, f0, f90);
  vec3 through = transmitted_light(s.base_color, s.roughness, f0, f90, s.ior, s.thickness, s.attenuation_color,
                                   s.attenuation_distance, s.dispersion, n, v, world);
  vec3 change = s.transmission * s.occlusion * ((1.0 - s.metallic) * through - diffuse);
  if (has_sheen(s))
    change *= 1.0 - max(s.sheen_color.r, max(s.sheen_color.g, s.sheen_color.b)) *
                        sheen_albedo(dot(n, v), s.sheen_roughness);
  return change * coat_transmission(s, v);
}

#endif
