// A pass's binding list (shared/*.h) declared in GLSL, so that each binding is described once: the
// list's entries are X(binding, type, stages, qualifiers, name, contents), of which the host reads
// the first three for the descriptor-set layout (versor/gpu/binding_list.h) and a shader expands
// the list with VERSOR_DECLARE_BINDING into its set 0 declarations:
//
//   VERSOR_CULL_BINDINGS(VERSOR_DECLARE_BINDING)
//
// The last three arguments by type:
//   storage_buffer  qualifiers (readonly, writeonly or none), the block's name, its members
//   sampled_image   none, the sampler type, the sampler's name
// A shader declares the whole list: what a stage leaves unread it does not use, and the host
// pushes every binding of the layout.
#ifndef VERSOR_BINDINGS_GLSL
#define VERSOR_BINDINGS_GLSL

#define VERSOR_DECLARE_BINDING(binding, type, stages, qualifiers, name, contents) \
  VERSOR_DECLARE_##type(binding, qualifiers, name, contents)

#define VERSOR_DECLARE_storage_buffer(binding_index, qualifiers, block, members) \
  layout(std430, set = 0, binding = binding_index) qualifiers buffer block { members; };

#define VERSOR_DECLARE_sampled_image(binding_index, qualifiers, sampler_type, sampler_name) \
  layout(set = 0, binding = binding_index) uniform sampler_type sampler_name;

#endif
