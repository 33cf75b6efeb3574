find_package(GTest REQUIRED)
include(GoogleTest)

# Every test that touches Vulkan runs on this device with validation on (tests/support/gpu_test.h
# enables the layer itself; VERSOR_VALIDATION covers the programs the tests start).
# Every option is as users get it (shadows on among them); a test about something else that
# needs other options names them.
# The pipeline cache in the build tree: runs of the suite share it, and nothing is written to $HOME.
set(VERSOR_TEST_ENVIRONMENT "VERSOR_DEVICE=lavapipe;VERSOR_VALIDATION=sync;VERSOR_PIPELINE_CACHE=${CMAKE_BINARY_DIR}/pipeline-cache")

set(VERSOR_DEFAULT_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets/gltf")
# The shared models the registered tests name on their command lines: $VERSOR_ASSETS at configure
# time, else the default folder (the GoogleTest programs read VERSOR_ASSETS when they run).
if(DEFINED ENV{VERSOR_ASSETS})
  set(VERSOR_ASSETS_DIR $ENV{VERSOR_ASSETS})
else()
  set(VERSOR_ASSETS_DIR ${VERSOR_DEFAULT_ASSETS})
endif()
# versor_models_prefix(VAR args...): in VAR, what goes in front of a test's command whose
# arguments name shared models (paths under VERSOR_ASSETS_DIR), empty when none does:
# tests/support/with_models.sh, which fails the test naming a missing model where the assets
# folder exists and skips it (status 77, the tests' SKIP_RETURN_CODE) where there is none, as
# the GoogleTest programs do (tests/support/assets.h).
function(versor_models_prefix var)
  set(models)
  foreach(arg IN LISTS ARGN)
    string(FIND "${arg}" "${VERSOR_ASSETS_DIR}/" at)
    if(at EQUAL 0)
      list(APPEND models ${arg})
    endif()
  endforeach()
  set(prefix)
  if(models)
    set(prefix ${CMAKE_CURRENT_SOURCE_DIR}/support/with_models.sh ${VERSOR_ASSETS_DIR} ${models} --)
  endif()
  set(${var} ${prefix} PARENT_SCOPE)
endfunction()
# versor_add_model_test(NAME command...): add_test for a command that names shared models.
function(versor_add_model_test name)
  versor_models_prefix(with_models ${ARGN})
  add_test(NAME ${name} COMMAND ${with_models} ${ARGN})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()
# Writes the quantized and meshopt-compressed copies of the models that the packed-model tests
# draw (Debian package gltfpack; tools/setup.sh installs it).
find_program(VERSOR_GLTFPACK gltfpack REQUIRED)

# versor_add_gtest(TARGET SOURCES... [ENVIRONMENT VAR=VALUE...]): a GoogleTest program whose
# tests run in the suite's environment, plus the variables given.
function(versor_add_gtest target)
  cmake_parse_arguments(PARSE_ARGV 1 GTEST "" "" "ENVIRONMENT")
  add_executable(${target} ${GTEST_UNPARSED_ARGUMENTS})
  target_compile_definitions(${target} PRIVATE VERSOR_DEFAULT_ASSETS="${VERSOR_DEFAULT_ASSETS}"
                             VERSOR_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
                             VERSOR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             VERSOR_GLTFPACK="${VERSOR_GLTFPACK}"
                                               VERSOR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/scene/data")
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${target} PRIVATE versor::engine versor_image_metric GTest::gtest GTest::gtest_main)
  versor_set_warnings(${target})
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST)
  # The environment is set on the discovered tests by a script of its own: gtest_discover_tests
  # (CMake 3.25) keeps only the first variable of a list given as a property.
  set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_environment.cmake)
  file(WRITE ${script}
       "foreach(test IN LISTS ${target}_TESTS)\n"
       "  set_tests_properties(\"\${test}\" PROPERTIES ENVIRONMENT\n"
       "                       \"${VERSOR_TEST_ENVIRONMENT};${GTEST_ENVIRONMENT}\")\n"
       "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

versor_add_gtest(versor_cpu_tests
  math/quaternion_test.cpp
  math/tone_mapping_test.cpp
  math/spatial_test.cpp
  math/dual_quaternion_test.cpp
  math/tangent_frame_test.cpp
  math/perspective_test.cpp
  math/quaternion_packing_test.cpp
  math/compact_frame_test.cpp
  math/octahedral_test.cpp
  math/simd_kernels_test.cpp
  math/simd_kernels_portable_test.cpp
  geometry/procedural_mesh_test.cpp
  geometry/mesh_test.cpp
  geometry/hemisphere_test.cpp
  geometry/compact_vertices_test.cpp
  geometry/area_distribution_test.cpp
  geometry/lod_chain_test.cpp
  geometry/tangent_generation_test.cpp
  tools/image_metric_test.cpp
  scene/gltf_import_test.cpp
  scene/compact_vertices_models_test.cpp
  scene/shadow_views_test.cpp
  scene/posed_bounds_test.cpp
  scene/view_culling_test.cpp
  scene/vsr_format_test.cpp
  scene/material_variants_test.cpp
  scene/gltf_bad_input_test.cpp
  scene/gltf_features_test.cpp
  scene/gltf_compression_test.cpp
  scene/mikktspace_agreement_test.cpp
  scene/animation_test.cpp
  scene/animated_mirror_test.cpp
  scene/scene_validation_test.cpp
  scene/levels_of_detail_test.cpp)

versor_add_gtest(versor_gpu_tests
  gpu/context_test.cpp
  gpu/validation_test.cpp
  gpu/shader_test.cpp
  gpu/pipeline_cache_test.cpp
  gpu/quat_parity_test.cpp
  render/offscreen_renderer_test.cpp
  render/pbr_oracle_test.cpp
  render/layered_materials_test.cpp
  render/texture_formats_test.cpp
  render/transmission_test.cpp
  render/anisotropy_test.cpp
  render/texture_sampling_test.cpp
  render/background_test.cpp
  render/alpha_test.cpp
  render/texture_transform_test.cpp
  render/material_features_test.cpp
  render/tone_mapping_test.cpp
  render/unlit_test.cpp
  render/frame_agreement_test.cpp
  render/vertex_format_test.cpp
  render/packed_models_test.cpp
  render/cameras_scenes_test.cpp
  render/instancing_test.cpp
  render/morph_test.cpp
  render/shadow_test.cpp
  render/points_lines_test.cpp
  render/deferred_test.cpp
  render/surface_bake_test.cpp
  render/surface_sampling_test.cpp
  render/particles_test.cpp
  render/fur_test.cpp
  render/culling_test.cpp
  render/skinning_test.cpp
  render/embedding_test.cpp
  render/renderer_test.cpp
  render/frame_path_test.cpp
  render/frames_in_flight_test.cpp
  render/levels_of_detail_test.cpp
  render/renderer_guarantee_test.cpp)
# EXT_texture_webp: the tests encode their own WebP textures.
target_link_libraries(versor_gpu_tests PRIVATE PkgConfig::WEBP)
# The list of every shader module the build produces (cmake/VersorShaders.cmake), for the test
# that loads and validates each one; spirv-val is the one the build runs.
get_property(VERSOR_SHADER_MODULES GLOBAL PROPERTY VERSOR_SHADER_MODULES)
set(header "// Generated by tests/CMakeLists.txt: every SPIR-V module the build compiles.\n")
string(APPEND header "#pragma once\n\nnamespace versor::test {\n\n")
string(APPEND header "inline constexpr const char* kBuiltShaderModules[] = {\n")
foreach(module IN LISTS VERSOR_SHADER_MODULES)
  string(APPEND header "    \"${module}\",\n")
endforeach()
string(APPEND header "};\n\n}  // namespace versor::test\n")
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/built_shader_modules.h CONTENT "${header}"
     @ONLY)
target_include_directories(versor_gpu_tests PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(versor_gpu_tests PRIVATE VERSOR_SPIRV_VAL="${SPIRV_VAL}")

# Golden images: render with the programs users run, compare with versor-diff.
set(VERSOR_GOLDEN_OUTPUT ${CMAKE_BINARY_DIR}/test-output/golden)
# versor_add_golden(NAME [PROGRAM target] args...): the program defaults to versor-view.
function(versor_add_golden name)
  set(program versor-view)
  set(args ${ARGN})
  if(ARGC GREATER 2 AND ARGV1 STREQUAL "PROGRAM")
    set(program ${ARGV2})
    list(REMOVE_AT args 0 1)
  endif()
  versor_models_prefix(with_models ${args})
  add_test(NAME golden.${name}
           COMMAND ${with_models} ${CMAKE_COMMAND}
                   -DVIEW=$<TARGET_FILE:${program}> -DDIFF=$<TARGET_FILE:versor-diff>
                   -DNAME=${name} -DGOLDEN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/golden
                   -DOUTPUT_DIR=${VERSOR_GOLDEN_OUTPUT} "-DVIEW_ARGS=${args}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_test.cmake)
  set_tests_properties(golden.${name} PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
                       SKIP_RETURN_CODE 77)
endfunction()
# versor_add_run(NAME STATUS REGEX program args...): the program's exit status must be STATUS, its
# output must match REGEX and hold no validation message (tests/expect_run.cmake).
function(versor_add_run name status regex)
  set(command ${ARGN})
  list(GET command 0 program)
  list(POP_FRONT command)
  list(PREPEND command $<TARGET_FILE:${program}>)
  string(REPLACE ";" "|" command_arg "${command}")  # expect_run.cmake splits it again
  versor_models_prefix(with_models ${command})
  add_test(NAME ${name} COMMAND ${with_models} ${CMAKE_COMMAND} "-DCOMMAND=${command_arg}"
                                -DSTATUS=${status} "-DREGEX=${regex}"
                                -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
                       SKIP_RETURN_CODE 77)
endfunction()

versor_add_golden(default_scene --shadows on --scene default --size 320x240)
versor_add_golden(default_scene_tbn --shadows on --scene default --size 320x240 --tangents tbn)
versor_add_golden(default_scene_deferred --shadows on --scene default --size 320x240 --pipeline deferred)
versor_add_golden(default_scene_deferred_tbn --shadows on --scene default --size 320x240 --pipeline deferred --tangents tbn)
versor_add_golden(lights64_deferred --shadows on --scene lights64 --size 320x240 --pipeline deferred)
versor_add_golden(lights64_forward --shadows on --scene lights64 --size 320x240)
# The twisting tube at the height of its twist: dual quaternions keep its girth, linear blending
# (the reference pipeline) pinches it.
versor_add_golden(tube_quat --shadows on --scene tube --size 320x240 --time 2.0)
versor_add_golden(tube_tbn --shadows on --scene tube --size 320x240 --time 2.0 --tangents tbn)
# Particles streaming off the torus, 1.5 s after they started (docs/particles-and-fur.md).
versor_add_golden(particles_torus --shadows on --scene default --size 320x240 --particles --time 1.5)
versor_add_golden(particles_torus_deferred --shadows on --scene default --size 320x240 --particles --time 1.5 --pipeline deferred)
# Fur on the torus one second after it grew: leaning, drooping strands with their shadow.
versor_add_golden(fur_torus --shadows on --scene default --size 320x240 --fur --time 1.0)
versor_add_golden(fur_torus_deferred --shadows on --scene default --size 320x240 --fur --time 1.0 --pipeline deferred)
versor_add_golden(tube_deferred --shadows on --scene tube --size 320x240 --time 2.0 --pipeline deferred)
# The compositing embedding sample: the application's backdrop and panels with Versor's pictures.
versor_add_golden(embed_composite PROGRAM versor-embed-composite)
# The surface-baking sample: frames drawn from the torus' bake, forward and deferred.
versor_add_golden(surface_frames PROGRAM versor-surface-frames --size 320x240 --step 16 --bake-size 128)
versor_add_golden(surface_frames_deferred PROGRAM versor-surface-frames --size 320x240 --step 16
                  --bake-size 128 --pipeline deferred)

# Every shared model through both frames, and deferred, small; animated ones posed 0.75 s into their
# first animation (skinned ones skinned by the compute pass). A missing model fails its test where the
# assets folder exists (versor_models_prefix).
# These check the tangent frames, so they use the chapter's Phong model (--shading phong); the
# material goldens below use the files' metallic-roughness materials. Every model golden is drawn
# without shadows so that it shows its own feature; the built-in scenes' goldens show shadows.
# The particles sample: CesiumMan walking, particles streaming off his skinned surface.
versor_add_golden(particles_cesium_man PROGRAM versor-particles ${VERSOR_ASSETS_DIR}/CesiumMan/CesiumMan.glb --time 1.0)
# And fur on him, following his skin.
versor_add_golden(fur_cesium_man PROGRAM versor-particles ${VERSOR_ASSETS_DIR}/CesiumMan/CesiumMan.glb --fur --no-particles --time 1.0)
set(VERSOR_GOLDEN_MODELS
  Avocado/Avocado.gltf Box/Box.glb BoxTextured/BoxTextured.glb CesiumMan/CesiumMan.glb Duck/Duck.glb
  FlightHelmet/FlightHelmet.gltf Fox/Fox.glb MultiUVTest/MultiUVTest.glb NegativeScaleTest/NegativeScaleTest.glb
  NormalTangentMirrorTest/NormalTangentMirrorTest.glb NormalTangentTest/NormalTangentTest.glb
  OrientationTest/OrientationTest.glb RiggedFigure/RiggedFigure.glb RiggedSimple/RiggedSimple.glb
  SimpleMeshes/SimpleMeshes.gltf SimpleSkin/SimpleSkin.gltf Suzanne/Suzanne.gltf
  TextureCoordinateTest/TextureCoordinateTest.glb WaterBottle/WaterBottle.gltf)
foreach(model IN LISTS VERSOR_GOLDEN_MODELS)
  get_filename_component(stem ${model} NAME_WE)
  foreach(tangents quat tbn)
    versor_add_golden(${stem}_${tangents} ${VERSOR_ASSETS_DIR}/${model} --size 200x150 --shadows off --tangents ${tangents}
                      --time 0.75 --shading phong)
  endforeach()
  versor_add_golden(${stem}_deferred ${VERSOR_ASSETS_DIR}/${model} --size 200x150 --shadows off --pipeline deferred
                    --time 0.75 --shading phong)
endforeach()

# The files' metallic-roughness materials (docs/materials.md), forward and deferred.
foreach(model AlphaBlendModeTest/AlphaBlendModeTest.gltf TextureTransformTest/TextureTransformTest.gltf
              MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf VertexColorTest/VertexColorTest.gltf
              EmissiveStrengthTest/EmissiveStrengthTest.gltf WaterBottle/WaterBottle.gltf
              AnisotropyRotationTest/AnisotropyRotationTest.gltf AnisotropyStrengthTest/AnisotropyStrengthTest.gltf
              TextureSettingsTest/TextureSettingsTest.gltf
              TextureLinearInterpolationTest/TextureLinearInterpolationTest.gltf
              TextureEncodingTest/TextureEncodingTest.gltf)
  get_filename_component(stem ${model} NAME_WE)
  versor_add_golden(${stem}_pbr ${VERSOR_ASSETS_DIR}/${model} --size 320x240 --shadows off)
  versor_add_golden(${stem}_pbr_deferred ${VERSOR_ASSETS_DIR}/${model} --size 320x240 --shadows off --pipeline deferred)
endforeach()
# The material extensions' models (../shared/assets/gltf-materials, beside the assets folder),
# forward and deferred.
set(VERSOR_MATERIAL_MODELS_DIR ${VERSOR_ASSETS_DIR}/../gltf-materials)
foreach(model UnlitTest/UnlitTest.gltf ClearCoatTest/ClearCoatTest.gltf ClearCoatCarPaint/ClearCoatCarPaint.gltf
              SheenCloth/SheenCloth.gltf SpecularTest/SpecularTest.gltf
              MaterialsVariantsShoe/MaterialsVariantsShoe.gltf TransmissionTest/TransmissionTest.gltf
              TransmissionRoughnessTest/TransmissionRoughnessTest.gltf AttenuationTest/AttenuationTest.gltf
              IridescenceSuzanne/IridescenceSuzanne.gltf)
  get_filename_component(stem ${model} NAME_WE)
  versor_add_golden(${stem}_pbr ${VERSOR_MATERIAL_MODELS_DIR}/${model} --size 320x240 --shadows off)
  versor_add_golden(${stem}_pbr_deferred ${VERSOR_MATERIAL_MODELS_DIR}/${model} --size 320x240 --shadows off --pipeline deferred)
endforeach()
# KHR_materials_variants: the shoe in its "street" variant (the loop above draws the file's own
# materials).
versor_add_golden(MaterialsVariantsShoe_street ${VERSOR_MATERIAL_MODELS_DIR}/MaterialsVariantsShoe/MaterialsVariantsShoe.gltf
                  --size 320x240 --shadows off --variant street)
versor_add_golden(MaterialsVariantsShoe_street_deferred ${VERSOR_MATERIAL_MODELS_DIR}/MaterialsVariantsShoe/MaterialsVariantsShoe.gltf
                  --size 320x240 --shadows off --variant street --pipeline deferred)
# Tone mapping (docs/materials.md, "Tone mapping"): a lamp whose shade its own lights make brighter
# than 1, in each curve, and the neutral curve deferred.
foreach(curve linear neutral aces)
  versor_add_golden(LightsPunctualLamp_${curve} ${VERSOR_ASSETS_DIR}/LightsPunctualLamp/LightsPunctualLamp.gltf
                    --size 320x240 --shadows off --tone-mapping ${curve})
endforeach()
versor_add_golden(LightsPunctualLamp_neutral_deferred ${VERSOR_ASSETS_DIR}/LightsPunctualLamp/LightsPunctualLamp.gltf
                  --size 320x240 --shadows off --tone-mapping neutral --pipeline deferred)
# glTF features beyond triangles and materials (docs/gltf-files.md), forward and deferred: sparse
# accessors, points and lines, GPU instancing, morph targets (posed 1 s into their animation), an
# orthographic camera, a scene other than the default, node animation.
foreach(case "SimpleSparseAccessor/SimpleSparseAccessor.gltf|SimpleSparseAccessor|"
             "MeshPrimitiveModes/MeshPrimitiveModes.gltf|MeshPrimitiveModes|"
             "SimpleInstancing/SimpleInstancing.gltf|SimpleInstancing|"
             "AnimatedMorphCube/AnimatedMorphCube.gltf|AnimatedMorphCube|--time;1.0"
             "MorphStressTest/MorphStressTest.gltf|MorphStressTest|--time;1.0"
             "SimpleMorph/SimpleMorph.gltf|SimpleMorph|--time;1.0"
             "MorphPrimitivesTest/MorphPrimitivesTest.gltf|MorphPrimitivesTest|"
             "Cameras/Cameras.gltf|Cameras_orthographic|--camera;1"
             "MultipleScenes/MultipleScenes.gltf|MultipleScenes_scene0|--gltf-scene;0"
             "BoxAnimated/BoxAnimated.gltf|BoxAnimated|--time;1.0"
             "AnimatedTriangle/AnimatedTriangle.gltf|AnimatedTriangle|--time;0.25")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 model)
  list(GET parts 1 stem)
  list(SUBLIST parts 2 -1 extra)
  versor_add_golden(${stem}_gltf ${VERSOR_ASSETS_DIR}/${model} --size 320x240 --shadows off ${extra})
  versor_add_golden(${stem}_gltf_deferred ${VERSOR_ASSETS_DIR}/${model} --size 320x240 --shadows off --pipeline deferred
                    ${extra})
endforeach()
versor_add_golden(WaterBottle_pbr_sky ${VERSOR_ASSETS_DIR}/WaterBottle/WaterBottle.gltf --size 320x240 --shadows off
                  --background environment)

# The programs answer --help and reject bad input with a clear message and exit status.
versor_add_run(cli.view_help 0 "usage: versor-view" versor-view --help)
versor_add_run(cli.diff_help 0 "usage: versor-diff" versor-diff --help)
versor_add_run(cli.view_bad_size_message 1 "--size wants WxH" versor-view --size 0x10)
versor_add_run(cli.view_bad_tone_mapping 1 "--tone-mapping wants linear, neutral or aces, got 'filmic'"
               versor-view --headless --tone-mapping filmic)
versor_add_run(cli.view_unknown_variant 2
               "MaterialsVariantsShoe.gltf: scene 'MaterialsVariantsShoe': no material variant 'desert'; it has 0 'midnight', 1 'beach', 2 'street'"
               versor-view --headless --variant desert
               ${VERSOR_ASSETS_DIR}/../gltf-materials/MaterialsVariantsShoe/MaterialsVariantsShoe.gltf)
versor_add_run(cli.view_variant_without_variants 2 "scene 'default': no material variant '0'; it has none"
               versor-view --headless --variant 0)
versor_add_run(cli.view_bad_exposure 1 "--exposure wants an exposure from -20 to 20 EV, got 'bright'"
               versor-view --headless --exposure bright)
versor_add_run(cli.view_bad_vertex_format 1 "--vertex-format wants compact or float, got 'half'"
               versor-view --vertex-format half)
versor_add_run(cli.view_vertex_format_float 0 "vertices: 9559, float format"
               versor-view --vertex-format float --size 64x48 --validation --out ${CMAKE_BINARY_DIR}/vertex-format-float.png)
versor_add_run(cli.view_unknown_device 2 "no usable Vulkan device matches 'no-such-device'.*llvmpipe"
               versor-view --device no-such-device --out unused.png)
versor_add_run(cli.view_unwritable_output 2 "cannot write PNG /proc/versor-test.png"
               versor-view --size 64x64 --out /proc/versor-test.png)
versor_add_run(cli.diff_missing_file 2 "cannot read image /nonexistent/a.png: no such file"
               versor-diff /nonexistent/a.png /nonexistent/b.png)

# The importer and .vsr fuzzers, built with clang in build-fuzz/ and run for a bounded time.
add_test(NAME fuzz.bounded COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzzers.sh 30
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(fuzz.bounded PROPERTIES TIMEOUT 900 RUN_SERIAL FALSE SKIP_RETURN_CODE 77)

# The processed glTF that versor-convert writes passes the Khronos glTF validator.
add_test(NAME gltf_export.khronos_validator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene/gltf_export_validation.sh $<TARGET_FILE:versor-convert>
                 ${CMAKE_BINARY_DIR}/test-output/gltf-export)
set_tests_properties(gltf_export.khronos_validator PROPERTIES SKIP_RETURN_CODE 77)

# --gltf-out writes what the compact stream decodes to.
versor_add_model_test(gltf_export.compact_vertices
                      ${CMAKE_CURRENT_SOURCE_DIR}/scene/gltf_out_compact.sh $<TARGET_FILE:versor-convert>
                      ${VERSOR_ASSETS_DIR}/WaterBottle/WaterBottle.gltf
                      ${CMAKE_BINARY_DIR}/test-output/gltf-out-compact)

# versor-convert's command line.
versor_add_run(cli.convert_help 0 "usage: versor-convert.*--stats-json" versor-convert --help)
versor_add_run(cli.convert_no_output 1 "needs an output" versor-convert ${VERSOR_ASSETS_DIR}/Box/Box.glb)
versor_add_run(cli.convert_missing_input 2 "/nonexistent/in.gltf: no such file"
               versor-convert /nonexistent/in.gltf -o ${CMAKE_BINARY_DIR}/unused.vsr)
versor_add_run(cli.convert_refuse_unrepresentable 2 "node 'stretched': its transform has non-uniform scale"
               versor-convert ${CMAKE_CURRENT_SOURCE_DIR}/scene/data/transforms_cameras_lights.gltf
               --refuse-unrepresentable -o ${CMAKE_BINARY_DIR}/unused.vsr)
versor_add_run(cli.convert_bad_gltf_scene 1 "--gltf-scene wants a whole number"
               versor-convert ${VERSOR_ASSETS_DIR}/Box/Box.glb --gltf-scene two -o ${CMAKE_BINARY_DIR}/unused.vsr)
versor_add_run(cli.convert_missing_gltf_scene 2 "MultipleScenes.gltf has 2 scene\\(s\\); there is no scene 5"
               versor-convert ${VERSOR_ASSETS_DIR}/MultipleScenes/MultipleScenes.gltf --gltf-scene 5
               -o ${CMAKE_BINARY_DIR}/unused.vsr)
# The compact vertex stream's bytes and errors: CesiumMan is skinned (16 + 4 joints + 4 weights).
versor_add_run(cli.convert_compact_stats 0
               "compact vertex stream: 24.0 bytes per vertex \\(float: 72.0\\); max error normal 0.1[0-4][0-9], tangent 0.1[0-4][0-9] degrees, position 0.50 and UV 0.50 quantization steps.*; 0 quaternion signs lost"
               versor-convert ${VERSOR_ASSETS_DIR}/CesiumMan/CesiumMan.glb
               --stats-json ${CMAKE_BINARY_DIR}/CesiumMan-stats.json)
# Levels of detail stored at conversion and made at load; the new options' bad values.
versor_add_run(cli.convert_lods 0 "levels of detail: 1 meshes, [1-3] levels.*wrote .*avocado-lods.vsr"
               versor-convert ${VERSOR_ASSETS_DIR}/Avocado/Avocado.gltf --lods
               -o ${CMAKE_BINARY_DIR}/avocado-lods.vsr)
versor_add_run(cli.view_lods 0 "levels of detail: [1-9][0-9]* meshes, [1-9][0-9]* levels.*validation: 0 message"
               versor-view --lods --grid 3 --validation --headless --size 160x120
               --out ${CMAKE_BINARY_DIR}/unused.png)
versor_add_run(cli.view_bad_lod_error 1 "--lod-error wants pixels from 0 to 1000, got '-1'"
               versor-view --lod-error -1)
versor_add_run(cli.view_bad_frames_in_flight 1 "--frames-in-flight wants a whole number from 1 to 4, got '9'"
               versor-view --frames-in-flight 9)
versor_add_run(cli.view_bad_occlusion 1 "--occlusion wants on or off, got 'maybe'"
               versor-view --occlusion maybe)
versor_add_run(cli.view_missing_gltf_scene 2 "MultipleScenes.gltf has 2 scene\\(s\\); there is no scene 5"
               versor-view ${VERSOR_ASSETS_DIR}/MultipleScenes/MultipleScenes.gltf --gltf-scene 5
               --headless --out ${CMAKE_BINARY_DIR}/unused.png)

# In the sanitizer run (tests/sanitizer/run_suite.sh) the validation layer is preloaded so that its
# leaks can be named; GLFW then finds no Vulkan, so the windowed tests preload the driver only and
# leave leak checking off (AddressSanitizer and UBSan still watch them; the same code runs headless
# with leak checking in the GPU tests).
set(VERSOR_WINDOW_SANITIZER_ENVIRONMENT "")
if(VERSOR_SANITIZE)
  file(GLOB VERSOR_LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd.*.json)
  if(VERSOR_LAVAPIPE_ICD)
    list(GET VERSOR_LAVAPIPE_ICD 0 icd)
    file(READ ${icd} icd_json)
    string(JSON VERSOR_LAVAPIPE_DRIVER GET ${icd_json} ICD library_path)
  endif()
  set(VERSOR_WINDOW_SANITIZER_ENVIRONMENT
      "LD_PRELOAD=${VERSOR_LAVAPIPE_DRIVER};ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")
endif()

# The interactive viewer in a window under Xvfb: start, frames, resize, minimise, quit.
add_test(NAME view.window_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/window_test.sh $<TARGET_FILE:versor-view>)
set_tests_properties(view.window_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)
# The minimal embedding sample: the application's own instance, device and window, Versor drawing
# an animated model into its swapchain; the validation layer through the loader's environment.
versor_add_model_test(samples.embed_window_under_xvfb
                      xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp"
                      $<TARGET_FILE:versor-embed-window> ${VERSOR_ASSETS_DIR}/CesiumMan/CesiumMan.glb --frames 20)
set_tests_properties(samples.embed_window_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "rendered 20 frames of .* in an application's window"
  FAIL_REGULAR_EXPRESSION "Validation [A-Za-z ]*(Error|Warning)|VUID-|SYNC-HAZARD|versor-embed-window:" TIMEOUT 300)
# With particles streaming off the torus, stepped and drawn every frame of the script.
add_test(NAME view.window_particles_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/window_test.sh
         $<TARGET_FILE:versor-view> "" --particles)
set_tests_properties(view.window_particles_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)
versor_add_model_test(view.window_animation_under_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/render/window_test.sh
                      $<TARGET_FILE:versor-view> ${VERSOR_ASSETS_DIR}/CesiumMan/CesiumMan.glb)
set_tests_properties(view.window_animation_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)
versor_add_run(cli.bench_help 0 "usage: versor-bench" versor-bench --help)
# Short runs of the benchmarks, so that they keep working: exit status 0, no validation message,
# the last row of their table printed (the numbers are not checked).
versor_add_run(bench.frames_short 0 "\\| NormalTangentMirrorTest, 16 lights \\| [0-9]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\|"
               versor-bench frames --size 160x120 --frames 2)
versor_add_run(bench.skinning_short 0 "\\| spatial [^|]*\\| 32 \\| 2048 \\| \\+50% \\|"
               versor-bench skinning --frames 1)
versor_add_run(bench.table_short 0 "\\| bones in 64 KiB of uniform storage \\|[^\n]*\\| 1\\.50 \\|"
               versor-bench table --short)
set_tests_properties(bench.table_short PROPERTIES TIMEOUT 300)
versor_add_run(bench.math_short 0 "hardware threads.*\\| skin 1024 vertices, 4 bones, normals kept perpendicular \\| [^|]+ \\| [0-9.]+ \\| [^|]+ \\| [0-9.]+ \\| [0-9.]+ \\|"
               versor-bench math --short)
versor_add_run(bench.lights_short 0 "\\| 9 \\|.*G-buffer bytes per pixel, depth included: quaternion 32 .*TBN 36"
               versor-bench lights --size 160x120 --frames 1 --lights 1,8)
# The soak, short: three cycles (the first sets the level the others must come back to).
versor_add_run(bench.materials_short 0
               "\\| WaterBottle \\|.*\\| procedural sky.*G-buffer bytes per pixel, depth included: quaternion 32"
               versor-bench materials --size 160x120 --frames 1)
versor_add_run(bench.shadows_short 0
               "\\| point \\(cube\\) \\| 6 \\|.*shadow memory: atlas 16\\.0 MiB.*\\| 8 \\| 16 \\| 4 \\|"
               versor-bench shadows --size 160x120 --frames 1)
versor_add_run(bench.particles_short 0 "\\| 4096 \\| 4096 \\| [0-9.]+ \\| [0-9]+ \\|"
               versor-bench particles --short --size 160x120 --frames 1)
versor_add_run(bench.fur_short 0 "\\| 1000 \\| 4 \\| [0-9.]+ \\| [0-9]+ \\|"
               versor-bench fur --short --size 160x120 --frames 1)
versor_add_run(bench.culling_short 0 "\\| 16 \\| inside \\| [0-9]+ \\| [0-9.]+ \\|"
               versor-bench culling --short --size 160x120 --frames 1)
versor_add_run(bench.soak_short 0 "live allocations and resident memory came back to their level"
               versor-bench soak --cycles 3 --frames 1)
set_tests_properties(bench.soak_short PROPERTIES TIMEOUT 600)
versor_add_run(bench.gltf_files_short 0
               "\\| Fox \\| gltfpack -cc \\(meshopt\\) \\|.*\\| morph \\(8 targets"
               versor-bench gltf-files --frames 1)
versor_add_run(bench.vertices_short 0
               "\\| 256x256 torus \\| \\| compact / float \\| 0\\.200 \\|"
               versor-bench vertices --size 160x120 --frames 1 --short)
set_tests_properties(bench.vertices_short PROPERTIES TIMEOUT 300)
# The surface-baking sample answers --help and refuses an instance that does not exist.
versor_add_run(cli.surface_frames_help 0 "usage: versor-surface-frames" versor-surface-frames --help)
versor_add_run(cli.surface_frames_bad_instance 2 "there is no instance 9"
               versor-surface-frames --instance 9 --out ${CMAKE_BINARY_DIR}/test-output/never.png)
versor_add_run(cli.view_bad_pipeline 1 "--pipeline wants forward or deferred" versor-view --pipeline tiled)

# The installed package: an out-of-tree program finds it with find_package(Versor), links
# Versor::engine and renders a frame headless; the pkg-config file is checked too.
add_test(NAME install.out_of_tree_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:versor-diff>)
set_tests_properties(install.out_of_tree_consumer PROPERTIES
  # The consumer renders the built-in scene as a user would: with its shadows.
  ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT};VERSOR_SHADOWS=on" TIMEOUT 600
  PASS_REGULAR_EXPRESSION "installed package OK")
# The embedding samples answer --help too.
versor_add_run(cli.embed_window_help 0 "usage: versor-embed-window" versor-embed-window --help)
versor_add_run(cli.embed_composite_help 0 "usage: versor-embed-composite" versor-embed-composite --help)
versor_add_run(cli.particles_help 0 "usage: versor-particles" versor-particles --help)
versor_add_run(cli.particles_bad_model 2 "versor-particles: .*no-such-model.glb" versor-particles no-such-model.glb)

# The full-path mutation campaign (tests/mutation): mutants of real glTF and .vsr files through
# load, validation, upload, posing and a frame in both pipelines. It runs in the sanitizer build
# (preset asan), where a memory error stops it; a fixed seed keeps CI's mutants the same each run.
add_executable(versor-mutation-campaign mutation/mutation_campaign.cpp mutation/mutators.cpp)
target_include_directories(versor-mutation-campaign PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/mutation)
target_link_libraries(versor-mutation-campaign PRIVATE versor::engine versor_cli nlohmann_json::nlohmann_json)
versor_set_warnings(versor-mutation-campaign)
if(VERSOR_SANITIZE)
  set(VERSOR_MUTATION_SEEDS
      ${VERSOR_ASSETS_DIR}/Box/Box.glb ${VERSOR_ASSETS_DIR}/BoxTextured/BoxTextured.glb
      ${VERSOR_ASSETS_DIR}/RiggedSimple/RiggedSimple.glb ${VERSOR_ASSETS_DIR}/BoxAnimated/BoxAnimated.gltf
      ${VERSOR_ASSETS_DIR}/SimpleSkin/SimpleSkin.gltf ${VERSOR_ASSETS_DIR}/Cameras/Cameras.gltf
      ${VERSOR_ASSETS_DIR}/NegativeScaleTest/NegativeScaleTest.glb
      /usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf
      # the decoders of compressed and sparse data
      ${VERSOR_ASSETS_DIR}/SimpleSparseAccessor/SimpleSparseAccessor.gltf
      ${VERSOR_ASSETS_DIR}/AnimatedMorphCube/AnimatedMorphCube.gltf
      ${VERSOR_ASSETS_DIR}/MeshPrimitiveModes/MeshPrimitiveModes.gltf
      ${VERSOR_ASSETS_DIR}/SimpleInstancing/SimpleInstancing.gltf
      ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxTextured.cc.glb
      ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxAnimated.q.glb)
  # gltfpack's forms of two seeds: meshopt-compressed (with a fallback buffer) and quantized.
  add_custom_command(
    OUTPUT ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxTextured.cc.glb
           ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxAnimated.q.glb
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/test-output/mutation-seeds
    COMMAND ${VERSOR_GLTFPACK} -cc -i ${VERSOR_ASSETS_DIR}/BoxTextured/BoxTextured.glb
            -o ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxTextured.cc.glb
    COMMAND ${VERSOR_GLTFPACK} -i ${VERSOR_ASSETS_DIR}/BoxAnimated/BoxAnimated.gltf
            -o ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxAnimated.q.glb
    VERBATIM)
  add_custom_target(versor_mutation_seeds ALL DEPENDS
                    ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxTextured.cc.glb
                    ${CMAKE_BINARY_DIR}/test-output/mutation-seeds/BoxAnimated.q.glb)
  foreach(kind gltf vsr)
    versor_add_model_test(mutation.bounded_${kind}
                          $<TARGET_FILE:versor-mutation-campaign> --kind ${kind} --mutants 400 --seed 1
                          --work ${CMAKE_BINARY_DIR}/test-output/mutants-${kind} ${VERSOR_MUTATION_SEEDS})
    set_tests_properties(mutation.bounded_${kind} PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}" TIMEOUT 900)
  endforeach()
endif()
# The panel and scripted screenshots: the window without the panel is the headless picture, with
# it it is not (tests/render/panel_test.sh); on the default scene and on a glTF model.
add_test(NAME view.panel_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/panel_test.sh
         $<TARGET_FILE:versor-view> $<TARGET_FILE:versor-diff> ${CMAKE_BINARY_DIR}/test-output/panel)
set_tests_properties(view.panel_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)
versor_add_model_test(view.panel_model_under_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/render/panel_test.sh
                      $<TARGET_FILE:versor-view> $<TARGET_FILE:versor-diff> ${CMAKE_BINARY_DIR}/test-output/panel-model
                      ${VERSOR_ASSETS_DIR}/WaterBottle/WaterBottle.gltf)
set_tests_properties(view.panel_model_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)
# Files opened in the window: a damaged one keeps the scene, a good one replaces it, a changed
# one is read again (tests/render/open_files_test.sh).
versor_add_model_test(view.open_files_under_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/render/open_files_test.sh
                      $<TARGET_FILE:versor-view> $<TARGET_FILE:versor-diff> ${CMAKE_BINARY_DIR}/test-output/open-files
                      ${VERSOR_ASSETS_DIR}/Box/Box.glb ${VERSOR_ASSETS_DIR}/Duck/Duck.glb)
set_tests_properties(view.open_files_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)
versor_add_run(cli.view_bad_script 2 "bad_script.txt:1: unknown action 'jump'"
               versor-view --script ${CMAKE_CURRENT_SOURCE_DIR}/render/data/bad_script.txt)
# With fur on CesiumMan walking: grown, stepped with his pose and drawn every frame of the script.
versor_add_model_test(view.window_fur_under_xvfb ${CMAKE_CURRENT_SOURCE_DIR}/render/window_test.sh
                      $<TARGET_FILE:versor-view> ${VERSOR_ASSETS_DIR}/CesiumMan/CesiumMan.glb --fur --fur-strands 8000)
set_tests_properties(view.window_fur_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 300)

# Steady frames as embedding programs and the viewer draw them for hours, with default options:
# no shader compiled after the first frames (the compile counter preloaded counts the driver's
# compiles) and resident memory flat (docs/robustness.md, "Shader compiles per draw"). A program
# of their own, so that the counter and the memory they measure are theirs alone. The memory
# test's device has the validation layer's standard checks (VERSOR_VALIDATION=on replaces the
# suite's "sync"): synchronization validation keeps a record of every frame drawn (the suite's
# device, which the compile tests use, has it still).
set(VERSOR_COMPILE_COUNTER ${CMAKE_BINARY_DIR}/lib/libversor_compile_counter.so)
versor_add_gtest(versor_steady_tests render/steady_frames_test.cpp
                 ENVIRONMENT "LD_PRELOAD=${VERSOR_COMPILE_COUNTER}" "VERSOR_VALIDATION=on")
target_include_directories(versor_steady_tests PRIVATE ${CMAKE_SOURCE_DIR}/tools/cli)
add_dependencies(versor_steady_tests versor_compile_counter)
# The viewer left open with default options: 240 window frames under Xvfb, no compile after frame
# 40 and resident memory within 32 MiB of frame 40's.
add_test(NAME view.window_steady_under_xvfb
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/window_steady_test.sh $<TARGET_FILE:versor-view>
                 ${VERSOR_COMPILE_COUNTER} 240 32 --size 640x360)
set_tests_properties(view.window_steady_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;${VERSOR_WINDOW_SANITIZER_ENVIRONMENT}" TIMEOUT 600)

# The documentation's diagrams are what their committed Graphviz sources draw.
add_test(NAME docs.data_flow_picture_is_current
         COMMAND ${CMAKE_SOURCE_DIR}/tools/draw-diagrams.sh --check)
