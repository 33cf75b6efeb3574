// KHR_materials_iridescence: the Fresnel reflectance of a thin dielectric film over the base
// (Belcour and Barla 2017, "A Practical Extension to Microfacet Theory for the Modeling of
// Varying Iridescence"), as the specification's reference and the Khronos Sample Viewer evaluate
// it: the two interfaces' Fresnel terms, the phase of the film's optical path difference, and the
// first interference orders integrated against the CIE XYZ sensitivities in Fourier space, taken
// to linear sRGB. tests/support/gltf_brdf.h is its CPU twin.
#ifndef VERSOR_IRIDESCENCE_GLSL
#define VERSOR_IRIDESCENCE_GLSL

const mat3 kXyzToLinearSrgb = mat3(3.2404542, -0.9692660, 0.0556434, -1.5371385, 1.8760108, -0.2040259,
                                   -0.4985314, 0.0415560, 1.0572252);

float ior_to_f0(float transmitted, float incident) {
  float r = (transmitted - incident) / (transmitted + incident);
  return r * r;
}

vec3 ior_to_f0(vec3 transmitted, float incident) {
  vec3 r = (transmitted - incident) / (transmitted + incident);
  return r * r;
}

vec3 f0_to_ior(vec3 f0) {
  vec3 s = sqrt(clamp(f0, 0.0, 0.9999));
  return (1.0 + s) / (1.0 - s);
}

float schlick_scalar(float f0, float cos_theta) { return f0 + (1.0 - f0) * pow(clamp(1.0 - cos_theta, 0.0, 1.0), 5.0); }

// The XYZ sensitivity of an optical path difference (nm) with a phase shift, as linear sRGB.
vec3 film_sensitivity(float opd, vec3 shift) {
  const float two_pi = 6.28318530718;
  float phase = two_pi * opd * 1.0e-9;
  vec3 val = vec3(5.4856e-13, 4.4201e-13, 5.2481e-13);
  vec3 pos = vec3(1.6810e+06, 1.7953e+06, 2.2084e+06);
  vec3 var = vec3(4.3278e+09, 9.3046e+09, 6.6121e+09);
  vec3 xyz = val * sqrt(two_pi * var) * cos(pos * phase + shift) * exp(-phase * phase * var);
  xyz.x += 9.7470e-14 * sqrt(two_pi * 4.5282e+09) * cos(2.2399e+06 * phase + shift.x) * exp(-4.5282e+09 * phase * phase);
  return kXyzToLinearSrgb * (xyz / 1.0685e-7);
}

// The film's reflectance for a view at cos_theta to the normal: film ior `film_ior`, thickness
// in nanometres, over a base of reflectance `base_f0`, in air.
vec3 iridescence_fresnel(float film_ior, float cos_theta, float thickness, vec3 base_f0) {
  // A vanishing film takes the outside's ior.
  float ior = mix(1.0, film_ior, smoothstep(0.0, 0.03, thickness));
  float sin2 = (1.0 / (ior * ior)) * (1.0 - cos_theta * cos_theta);
  float cos2_sq = 1.0 - sin2;
  if (cos2_sq < 0.0) return vec3(1.0);  // total internal reflection
  float cos2 = sqrt(cos2_sq);
  // The air-film interface.
  float r12 = schlick_scalar(ior_to_f0(ior, 1.0), cos_theta);
  float t121 = 1.0 - r12;
  float phi12 = ior < 1.0 ? 3.14159265359 : 0.0;
  float phi21 = 3.14159265359 - phi12;
  // The film-base interface.
  vec3 base_ior = f0_to_ior(base_f0);
  vec3 r1 = ior_to_f0(base_ior, ior);
  vec3 r23 = r1 + (1.0 - r1) * pow(clamp(1.0 - cos2, 0.0, 1.0), 5.0);
  vec3 phi23 = vec3(base_ior.r < ior ? 3.14159265359 : 0.0, base_ior.g < ior ? 3.14159265359 : 0.0,
                    base_ior.b < ior ? 3.14159265359 : 0.0);
  float opd = 2.0 * ior * thickness * cos2;
  vec3 phi = vec3(phi21) + phi23;
  vec3 r123 = clamp(r12 * r23, 1e-5, 0.9999);
  vec3 rs = t121 * t121 * r23 / (1.0 - r123);
  vec3 reflectance = r12 + rs;  // the m = 0 term
  vec3 cm = rs - t121;
  vec3 amplitude = sqrt(r123);
  for (int m = 1; m <= 2; ++m) {
    cm *= amplitude;
    reflectance += cm * 2.0 * film_sensitivity(float(m) * opd, float(m) * phi);
  }
  return max(reflectance, vec3(0.0));  // colours outside the gamut clamped
}

#endif
