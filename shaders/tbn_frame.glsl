// The reference pipeline's per-fragment frame (the chapter's section 2.5.1, the "more costly"
// construction): the TBN matrix rebuilt from the interpolated NORMAL and TANGENT, the normal-map
// normal taken to world space through it. No quaternion code. Used by forward_tbn.frag.glsl and
// gbuffer_tbn.frag.glsl.
#ifndef VERSOR_TBN_FRAME_GLSL
#define VERSOR_TBN_FRAME_GLSL

// The mapped world normal for the tangent-space normal n_tangent; `tangent` receives the
// orthogonalized interpolated tangent. Back faces (double-sided materials) get the normal reversed.
vec3 tbn_mapped_normal(vec3 interpolated_normal, vec4 interpolated_tangent, vec3 n_tangent,
                       out vec3 tangent) {
  vec3 normal = normalize(interpolated_normal);
  tangent = normalize(interpolated_tangent.xyz - normal * dot(normal, interpolated_tangent.xyz));
  vec3 bitangent = cross(normal, tangent) * interpolated_tangent.w;
  vec3 n = normalize(mat3(tangent, bitangent, normal) * n_tangent);
  return gl_FrontFacing ? n : -n;
}

#endif
