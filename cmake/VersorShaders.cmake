# Shaders are named name.stage.glsl (stage: vert, frag, comp). Each compiles to
# ${VERSOR_SHADER_OUTPUT_DIR}/name.stage.spv with glslangValidator; the depfile makes a change to
# an included file (quat.glsl, shared/*.h) rebuild exactly the shaders that include it, and
# spirv-val checks every module right after it is produced.
set(VERSOR_SHADER_OUTPUT_DIR ${CMAKE_BINARY_DIR}/shaders)

function(versor_compile_shaders target)
  set(outputs)
  foreach(source IN LISTS ARGN)
    get_filename_component(name ${source} NAME)
    string(REGEX MATCH "\\.([a-z]+)\\.glsl$" stage_match ${name})
    if(NOT stage_match)
      message(FATAL_ERROR "Shader ${source} is not named name.stage.glsl")
    endif()
    set(stage ${CMAKE_MATCH_1})
    string(REGEX REPLACE "\\.glsl$" ".spv" spv_name ${name})
    set(output ${VERSOR_SHADER_OUTPUT_DIR}/${spv_name})
    set(depfile ${VERSOR_SHADER_OUTPUT_DIR}/${spv_name}.d)
    add_custom_command(
      OUTPUT ${output}
      COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -S ${stage} --quiet
              -I${CMAKE_SOURCE_DIR}/shaders --depfile ${depfile} -o ${output}
              ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      COMMAND ${SPIRV_VAL} --target-env vulkan1.3 ${output}
      DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${source}
      DEPFILE ${depfile}
      COMMENT "Compiling and validating shader ${name}"
      VERBATIM)
    list(APPEND outputs ${output})
  endforeach()
  add_custom_target(${target} ALL DEPENDS ${outputs})
endfunction()
