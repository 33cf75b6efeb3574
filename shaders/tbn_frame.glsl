// The reference pipeline's per-fragment frame (the chapter's section 2.5.1, the "more costly"
// construction): the TBN matrix rebuilt from the interpolated NORMAL and TANGENT, the normal-map
// normal taken to world space through it. No quaternion code. Used by forward_tbn.frag.glsl and
// gbuffer_tbn.frag.glsl.
#ifndef VERSOR_TBN_FRAME_GLSL
#define VERSOR_TBN_FRAME_GLSL

// Columns: the interpolated tangent orthogonalized against the normal, the bitangent with the
// handedness, the normal; all unit, world space.
mat3 tbn_matrix(vec3 interpolated_normal, vec4 interpolated_tangent) {
  vec3 normal = normalize(interpolated_normal);
  vec3 tangent = normalize(interpolated_tangent.xyz - normal * dot(normal, interpolated_tangent.xyz));
  return mat3(tangent, cross(normal, tangent) * interpolated_tangent.w, normal);
}

// The mapped world normal for the tangent-space normal n_tangent. Back faces (double-sided
// materials) get the normal reversed.
vec3 tbn_mapped_normal(mat3 tbn, vec3 n_tangent) {
  vec3 n = normalize(tbn * n_tangent);
  return gl_FrontFacing ? n : -n;
}

#endif
