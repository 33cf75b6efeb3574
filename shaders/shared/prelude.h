// Lets the headers in shaders/shared/ be read both as GLSL and as C++.
//
// Shared functions (VERSOR_SHARED_FUNCTION) use only what both languages read alike: uint and
// float scalars, unsigned arithmetic (which wraps in both), shifts and casts written float(x).
//
// Rules for shared structs: members are vec4, uvec4 or groups of four 32-bit scalars, so that the
// std430/std140 layout equals the C++ layout without padding surprises; every struct is followed
// by the checks of its size and offsets, VERSOR_CHECK_LAYOUT and VERSOR_CHECK_OFFSET (static_asserts
// in C++, nothing in GLSL).
#ifndef VERSOR_SHARED_PRELUDE_H
#define VERSOR_SHARED_PRELUDE_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

#define VERSOR_SHARED_BEGIN \
  namespace versor::shader {   \
  using vec2 = glm::vec2;      \
  using vec4 = glm::vec4;      \
  using uvec4 = glm::uvec4;    \
  using mat4 = glm::mat4;      \
  using uint = std::uint32_t;
#define VERSOR_SHARED_END }
// A function both sides compile: `inline` for C++, nothing for GLSL.
#define VERSOR_SHARED_FUNCTION inline
#define VERSOR_CHECK_LAYOUT(type, size) static_assert(sizeof(type) == (size), #type " size")
#define VERSOR_CHECK_OFFSET(type, member, offset) \
  static_assert(offsetof(type, member) == (offset), #type "." #member " offset")
#else
#define VERSOR_SHARED_BEGIN
#define VERSOR_SHARED_END
#define VERSOR_SHARED_FUNCTION
#define VERSOR_CHECK_LAYOUT(type, size)
#define VERSOR_CHECK_OFFSET(type, member, offset)
#endif

#endif
