// The G-buffer's layers target (shared/deferred.h, VERSOR_GBUFFER_LAYERS): what the material
// extensions add per pixel, packed into 128 bits (docs/materials.md gives the budget):
//   x  the clearcoat normal, octahedral, 16 + 16 bits, in the pixel's stored frame (its normal
//      +z): the lighting reads it back through that frame, as it reads the base normal
//   y  clearcoat factor, clearcoat roughness, sheen roughness, specular weight: 8 bits each
//   z  the dielectric's F0 (KHR_materials_ior and _specular), RGB, square-root encoded, 8 bits
//      each; the high 8 bits of the iridescence film
//   w  the sheen colour, RGB, square-root encoded, 8 bits each; the film's low 8 bits
// The film's 16 bits: its factor in 5 (steps of 1/31) over its thickness in 11 (steps of
// VERSOR_MAX_FILM_THICKNESS / 2047, 0.59 nm; interference colours change over a few nanometres).
// The film's ior is its material's shading slot's.
#ifndef VERSOR_GBUFFER_LAYERS_GLSL
#define VERSOR_GBUFFER_LAYERS_GLSL

// Octahedral mapping of a unit vector to [-1, 1]^2 and back.
vec2 octahedral_encode(vec3 v) {
  v /= abs(v.x) + abs(v.y) + abs(v.z);
  if (v.z < 0.0) {
    vec2 folded = (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
    return folded;
  }
  return v.xy;
}

vec3 octahedral_decode(vec2 e) {
  vec3 v = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (v.z < 0.0) v.xy = (1.0 - abs(v.yx)) * vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0);
  return normalize(v);
}

// Iridescence films thicker than this (nanometres) are stored at it.
const float VERSOR_MAX_FILM_THICKNESS = 1200.0;

uint pack_film(float factor, float thickness) {
  uint f = uint(clamp(factor, 0.0, 1.0) * 31.0 + 0.5);
  uint t = uint(clamp(thickness / VERSOR_MAX_FILM_THICKNESS, 0.0, 1.0) * 2047.0 + 0.5);
  return (f << 11) | t;
}

struct GBufferLayers {
  vec3 clearcoat_normal;  // in the stored frame
  float clearcoat;
  vec3 dielectric_f0;
  float clearcoat_roughness;
  vec3 sheen_color;
  float sheen_roughness;
  float specular_weight;
  float iridescence;
  float iridescence_thickness;  // nanometres
};

uvec4 pack_layers(GBufferLayers l) {
  return uvec4(packSnorm2x16(octahedral_encode(l.clearcoat_normal)),
               packUnorm4x8(vec4(l.clearcoat, l.clearcoat_roughness, l.sheen_roughness, l.specular_weight)),
               (packUnorm4x8(vec4(sqrt(clamp(l.dielectric_f0, 0.0, 1.0)), 0.0)) & 0x00FFFFFFu) |
                   ((pack_film(l.iridescence, l.iridescence_thickness) >> 8) << 24),
               (packUnorm4x8(vec4(sqrt(clamp(l.sheen_color, 0.0, 1.0)), 0.0)) & 0x00FFFFFFu) |
                   ((pack_film(l.iridescence, l.iridescence_thickness) & 0xFFu) << 24));
}

GBufferLayers unpack_layers(uvec4 bits) {
  GBufferLayers l;
  l.clearcoat_normal = octahedral_decode(unpackSnorm2x16(bits.x));
  vec4 numbers = unpackUnorm4x8(bits.y);
  l.clearcoat = numbers.x;
  l.clearcoat_roughness = numbers.y;
  l.sheen_roughness = numbers.z;
  l.specular_weight = numbers.w;
  vec3 f0 = unpackUnorm4x8(bits.z).rgb;
  l.dielectric_f0 = f0 * f0;
  vec3 sheen = unpackUnorm4x8(bits.w).rgb;
  l.sheen_color = sheen * sheen;
  uint film = ((bits.z >> 24) << 8) | (bits.w >> 24);
  l.iridescence = float(film >> 11) / 31.0;
  l.iridescence_thickness = float(film & 2047u) / 2047.0 * VERSOR_MAX_FILM_THICKNESS;
  return l;
}

#endif
