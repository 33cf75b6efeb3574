# One library, versor::engine, built from modules that depend one way:
#   math <- geometry <- scene      (no Vulkan)
#   gpu                            (Vulkan objects, knows no scene)
#   render                         (passes: uses scene and gpu)
# Each module is a folder; its public headers live in include/versor/<module>/.

set(VERSOR_MATH_SOURCES
    math/quaternion.cpp
    math/spatial.cpp
    math/dual_quaternion.cpp
    math/tangent_frame.cpp
    math/perspective.cpp
    math/quaternion_packing.cpp
    math/compact_frame.cpp
    math/octahedral.cpp
    math/tone_mapping.cpp)

set(VERSOR_GEOMETRY_SOURCES
    geometry/mesh.cpp
    geometry/area_distribution.cpp
    geometry/bounding_sphere.cpp
    geometry/lod_chain.cpp
    geometry/skinning.cpp
    geometry/morphing.cpp
    geometry/procedural_mesh.cpp
    geometry/mesh_topology.cpp
    geometry/hemisphere.cpp
    geometry/tangent_generation.cpp
    geometry/vertex_streams.cpp
    geometry/vertex_encoding.cpp
    geometry/compact_vertices.cpp)

set(VERSOR_SCENE_SOURCES
    scene/camera.cpp
    scene/scene.cpp
    scene/scene_validation.cpp
    scene/animation.cpp
    scene/gltf_animation.cpp
    scene/default_scene.cpp
    scene/gltf_accessors.cpp
    scene/gltf_import.cpp
    scene/gltf_materials.cpp
    scene/gltf_meshes.cpp
    scene/gltf_nodes.cpp
    scene/gltf_loader.cpp
    scene/gltf_meshopt.cpp
    scene/gltf_draco.cpp
    scene/gltf_export.cpp
    scene/gltf_structure.cpp
    scene/gltf_extensions.cpp
    scene/image_data.cpp
    scene/material.cpp
    scene/material_variants.cpp
    scene/environment_image.cpp
    scene/vsr_format.cpp
    scene/framing.cpp
    scene/posed_bounds.cpp
    scene/shadow_views.cpp
    scene/view_culling.cpp
    scene/grid_scene.cpp
    scene/levels_of_detail.cpp
    scene/fur_simulation.cpp
    scene/particle_simulation.cpp
    scene/scene_file.cpp
    scene/light.cpp)

set(VERSOR_GPU_SOURCES
    gpu/timestamps.cpp
    gpu/driver_compiles.cpp
    gpu/vk_check.cpp
    gpu/fault_injection.cpp
    gpu/context.cpp
    gpu/descriptor_sets.cpp
    gpu/validation.cpp
    gpu/memory.cpp
    gpu/buffer.cpp
    gpu/image.cpp
    gpu/commands.cpp
    gpu/shader.cpp
    gpu/image_file.cpp
    gpu/lazy_pipeline.cpp
    gpu/pipeline.cpp
    gpu/program.cpp
    gpu/pipeline_cache.cpp
    gpu/readback.cpp
    gpu/texture.cpp
    gpu/presenter.cpp
    gpu/swapchain.cpp)

set(VERSOR_RENDER_SOURCES
    render/resources/gpu_mesh.cpp
    render/resources/gpu_scene.cpp
    render/resources/environment.cpp
    render/resources/material_upload.cpp
    render/resources/scene_textures.cpp
    render/resources/view_uniforms.cpp
    render/passes/culling_pass.cpp
    render/resources/depth_pyramid.cpp
    render/passes/depth_pyramid_pass.cpp
    render/resources/draw_batches.cpp
    render/passes/draw_bindings.cpp
    render/passes/forward_pass.cpp
    render/resources/gbuffer.cpp
    render/passes/gbuffer_pass.cpp
    render/passes/deferred_lighting_pass.cpp
    render/passes/morph_pass.cpp
    render/resources/shadow_maps.cpp
    render/resources/transmission_source.cpp
    render/passes/shadow_pass.cpp
    render/passes/shadowed_pipeline.cpp
    render/passes/skinning_pass.cpp
    render/effects/surface_bake.cpp
    render/effects/surface_sampler.cpp
    render/effects/fur_pass.cpp
    render/effects/live_surface.cpp
    render/effects/surface_fur.cpp
    render/effects/surface_particles.cpp
    render/effects/particle_pass.cpp
    render/effects/surface_frames_pass.cpp
    render/passes/forward_tbn_pass.cpp
    render/passes/background_pass.cpp
    render/passes/blend_pass.cpp
    render/passes/points_lines_pass.cpp
    render/frame/scene_passes.cpp
    render/resources/render_targets.cpp
    render/resources/scene_geometry.cpp
    render/resources/frame_data_ring.cpp
    render/frame/offscreen_renderer.cpp
    render/frame/renderer.cpp)

# The math, geometry and scene modules are their own target so that the rule "no Vulkan below
# gpu" is enforced by the linker, not by convention.
add_library(versor_core STATIC ${VERSOR_MATH_SOURCES} ${VERSOR_GEOMETRY_SOURCES}
                               ${VERSOR_SCENE_SOURCES})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/version.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/include/versor/version.h @ONLY)
target_include_directories(versor_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>  # versor/version.h
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The compact frame's decoder must give the GLSL twin's bits: no fused multiply-adds.
set_source_files_properties(math/compact_frame.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(versor_core PRIVATE ${STB_INCLUDE_DIR})
# shared/compact_*.h: the compact vertex layout and constants, which the GLSL decoders share.
target_include_directories(versor_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/shaders>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/versor-shaders>)
find_package(Threads REQUIRED)
target_link_libraries(versor_core PUBLIC glm::glm PRIVATE Threads::Threads TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json ${STB_LIBRARY}
                                        meshoptimizer::meshoptimizer draco::draco PkgConfig::WEBP)
versor_set_warnings(versor_core)

add_library(versor_engine STATIC ${VERSOR_GPU_SOURCES} ${VERSOR_RENDER_SOURCES})
add_library(versor::engine ALIAS versor_engine)
target_include_directories(versor_engine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
         # shared/*.h: the GPU struct layouts that C++ and GLSL both include.
         $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/shaders>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/versor-shaders>
  PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(versor_engine PUBLIC versor_core Vulkan::Vulkan PRIVATE ${STB_LIBRARY} ${CMAKE_DL_LIBS})
# Where the build put the SPIR-V; the engine also looks beside the executable and in
# VERSOR_SHADER_DIR (gpu/shader.cpp), so nothing depends on the current directory.
target_compile_definitions(versor_engine PRIVATE
  VERSOR_SHADER_BUILD_DIR="${VERSOR_SHADER_OUTPUT_DIR}"
  VERSOR_SHADER_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/versor/shaders")
set_target_properties(versor_core PROPERTIES EXPORT_NAME core)
set_target_properties(versor_engine PROPERTIES EXPORT_NAME engine)
add_dependencies(versor_engine versor_shaders)
versor_set_warnings(versor_engine)
