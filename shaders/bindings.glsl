// A pass's binding list (shared/*.h) declared in GLSL, so that each binding is described once: the
// list's entries are X(binding, type, stages, qualifiers, name, contents), of which the host reads
// the first three for the descriptor-set layout (versor/gpu/binding_list.h) and a shader expands
// the list with VERSOR_DECLARE_BINDING into its set 0 declarations (the pushed set):
//
//   VERSOR_CULL_BINDINGS(VERSOR_DECLARE_BINDING)
//
// The last three arguments by type:
//   storage_buffer  qualifiers (readonly, writeonly or none), the block's name, its members (std430)
//   uniform_buffer  none, the block's name, its members (std140)
//   sampled_image   none, the sampler type, the sampler's name
//   storage_image   qualifiers (readonly, writeonly or none), the texel format, the image type
//                   and name
// A stage declares the entries whose `stages` include it (the build defines VERSOR_STAGE_vert,
// _frag or _comp from the shader's name), so that it names no binding its layout does not give
// it; what a stage declares and leaves unread it does not use, and the host pushes every binding
// of the layout.
#ifndef VERSOR_BINDINGS_GLSL
#define VERSOR_BINDINGS_GLSL

#define VERSOR_DECLARE_BINDING(binding, type, stages, qualifiers, name, contents) \
  VERSOR_DECLARE_IN_SET(0, binding, type, stages, qualifiers, name, contents)

// A list of a set written ahead (a material's textures: VERSOR_MATERIAL_TEXTURE_BINDINGS) is
// declared the same way in its own set.
#define VERSOR_DECLARE_MATERIAL_BINDING(binding, type, stages, qualifiers, name, contents) \
  VERSOR_DECLARE_IN_SET(VERSOR_MATERIAL_SET, binding, type, stages, qualifiers, name, contents)

#define VERSOR_DECLARE_IN_SET(set_index, binding, type, stages, qualifiers, name, contents) \
  VERSOR_IN_STAGE_##stages(VERSOR_DECLARE_##type(set_index, binding, qualifiers, name, contents))

#if defined(VERSOR_STAGE_vert)
#define VERSOR_IN_STAGE_vertex(declaration) declaration
#define VERSOR_IN_STAGE_fragment(declaration)
#define VERSOR_IN_STAGE_vertex_fragment(declaration) declaration
#define VERSOR_IN_STAGE_compute(declaration)
#elif defined(VERSOR_STAGE_frag)
#define VERSOR_IN_STAGE_vertex(declaration)
#define VERSOR_IN_STAGE_fragment(declaration) declaration
#define VERSOR_IN_STAGE_vertex_fragment(declaration) declaration
#define VERSOR_IN_STAGE_compute(declaration)
#elif defined(VERSOR_STAGE_comp)
#define VERSOR_IN_STAGE_vertex(declaration)
#define VERSOR_IN_STAGE_fragment(declaration)
#define VERSOR_IN_STAGE_vertex_fragment(declaration)
#define VERSOR_IN_STAGE_compute(declaration) declaration
#else
#error "bindings.glsl: compile with -DVERSOR_STAGE_vert, _frag or _comp (cmake/VersorShaders.cmake)"
#endif

#define VERSOR_DECLARE_storage_buffer(set_index, binding_index, qualifiers, block, members) \
  layout(std430, set = set_index, binding = binding_index) qualifiers buffer block { members; };

#define VERSOR_DECLARE_uniform_buffer(set_index, binding_index, qualifiers, block, members) \
  layout(std140, set = set_index, binding = binding_index) uniform block { members; };

#define VERSOR_DECLARE_sampled_image(set_index, binding_index, qualifiers, sampler_type, sampler_name) \
  layout(set = set_index, binding = binding_index) uniform sampler_type sampler_name;

#define VERSOR_DECLARE_storage_image(set_index, binding_index, qualifiers, format, image) \
  layout(set = set_index, binding = binding_index, format) uniform qualifiers image;

#endif
