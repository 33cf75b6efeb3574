# Shaders are named name.stage.glsl (stage: vert, frag, comp). Each compiles to
# ${VERSOR_SHADER_OUTPUT_DIR}/name.stage.spv with glslangValidator; the depfile makes a change to
# an included file (quat.glsl, shared/*.h) rebuild exactly the shaders that include it, and
# spirv-val checks every module right after it is produced. VERSOR_STAGE_<stage> tells a shader its
# stage (shaders/bindings.glsl declares a binding only in the stages its list gives it).
set(VERSOR_SHADER_OUTPUT_DIR ${CMAKE_BINARY_DIR}/shaders)

# One glslangValidator + spirv-val command: `source` to `spv_name` with the given -D definitions.
function(versor_shader_command source spv_name outputs_var)
  get_filename_component(name ${source} NAME)
  string(REGEX MATCH "\\.([a-z]+)\\.glsl$" stage_match ${name})
  if(NOT stage_match)
    message(FATAL_ERROR "Shader ${source} is not named name.stage.glsl")
  endif()
  set(stage ${CMAKE_MATCH_1})
  set(output ${VERSOR_SHADER_OUTPUT_DIR}/${spv_name})
  set(depfile ${VERSOR_SHADER_OUTPUT_DIR}/${spv_name}.d)
  set(defines)
  foreach(definition IN LISTS ARGN)
    list(APPEND defines -D${definition})
  endforeach()
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -S ${stage} --quiet
            -DVERSOR_STAGE_${stage} ${defines}
            -I${CMAKE_SOURCE_DIR}/shaders --depfile ${depfile} -o ${output}
            ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${output}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
    DEPFILE ${depfile}
    COMMENT "Compiling and validating shader ${spv_name}"
    VERBATIM)
  set(${outputs_var} ${${outputs_var}} ${output} PARENT_SCOPE)
endfunction()

# versor_compile_shaders(target a.vert.glsl b.frag.glsl ... [VARIANT suffix DEFINITION source...])
# A VARIANT compiles each of its sources again with one -D definition, to name_suffix.stage.spv.
function(versor_compile_shaders target)
  set(outputs)
  set(args ${ARGN})
  while(args)
    list(POP_FRONT args item)
    if(item STREQUAL "VARIANT")
      list(POP_FRONT args suffix definition)
      while(args)
        list(GET args 0 next)
        if(next STREQUAL "VARIANT")
          break()
        endif()
        list(POP_FRONT args source)
        get_filename_component(name ${source} NAME)
        string(REGEX REPLACE "^([^.]+)\\.([a-z]+)\\.glsl$" "\\1_${suffix}.\\2.spv" spv_name ${name})
        versor_shader_command(${source} ${spv_name} outputs ${definition})
      endwhile()
    else()
      get_filename_component(name ${item} NAME)
      string(REGEX REPLACE "\\.glsl$" ".spv" spv_name ${name})
      versor_shader_command(${item} ${spv_name} outputs)
    endif()
  endwhile()
  add_custom_target(${target} ALL DEPENDS ${outputs})
  # Every module the build produces, for the test that loads each one (tests/gpu/shader_test.cpp).
  set_property(GLOBAL APPEND PROPERTY VERSOR_SHADER_MODULES ${outputs})
endfunction()
