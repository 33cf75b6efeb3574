// KHR_materials_anisotropy: the direction in the tangent plane along which the specular lobe
// stretches, and the reflection vector the image-based light uses for such a lobe. The direction
// is the file's tangent-space vector (texture and rotation applied) carried onto the mapped
// normal's tangent plane by the shortest arc from the vertex normal, so that tangent, bitangent
// and mapped normal stay orthonormal in every pipeline: the forward pass in tangent space, the
// quaternion G-buffer (the stored frame turned about its normal, shared/deferred.h) and the TBN
// one (its tangent target).
#ifndef VERSOR_ANISOTROPY_GLSL
#define VERSOR_ANISOTROPY_GLSL

// The shortest rotation taking unit a onto unit b, applied to v (Rodrigues' formula with
// k = a x b, |k| = sin of the angle). Opposite a and b have no shortest arc: v is projected
// onto b's plane instead.
vec3 rotate_along_arc(vec3 a, vec3 b, vec3 v) {
  float c = dot(a, b);
  if (c < -0.9999) return normalize(v - b * dot(v, b));
  vec3 k = cross(a, b);
  return v * c + cross(k, v) + k * (dot(k, v) / (1.0 + c));
}

// The anisotropy tangent in tangent space for the tangent-space direction (x along TANGENT, y
// along the bitangent) and the mapped normal n (front face; unit).
vec3 anisotropy_tangent_space(vec2 direction, vec3 n) {
  return normalize(rotate_along_arc(vec3(0.0, 0.0, 1.0), n, vec3(direction, 0.0)));
}

// The normal the environment is reflected about for an anisotropic lobe (Filament's bent normal,
// as glTF's sample viewer uses it): the normal leaned towards the one that faces v across the
// stretched direction, the more the stronger and smoother the lobe. t: the anisotropy tangent.
vec3 anisotropic_reflection_normal(vec3 n, vec3 v, vec3 t, float anisotropy, float roughness) {
  vec3 b = cross(n, t);  // the unstretched direction
  vec3 facing = cross(cross(b, v), b);
  float bend = 1.0 - anisotropy * (1.0 - roughness);
  bend *= bend;
  bend *= bend;
  vec3 bent = mix(facing, n, bend);
  return dot(bent, bent) > 1e-12 ? normalize(bent) : n;
}

#endif
