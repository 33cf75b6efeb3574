find_package(GTest REQUIRED)
include(GoogleTest)

# Every test that touches Vulkan runs on this device with validation on (tests/support/gpu_test.h
# enables the layer itself; VERSOR_VALIDATION covers the programs the tests start).
set(VERSOR_TEST_ENVIRONMENT "VERSOR_DEVICE=lavapipe;VERSOR_VALIDATION=sync")

set(VERSOR_DEFAULT_ASSETS "${CMAKE_SOURCE_DIR}/../shared/assets/gltf")

function(versor_add_gtest target)
  add_executable(${target} ${ARGN})
  target_compile_definitions(${target} PRIVATE VERSOR_DEFAULT_ASSETS="${VERSOR_DEFAULT_ASSETS}"
                             VERSOR_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
                             VERSOR_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                               VERSOR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/scene/data")
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${target} PRIVATE versor::engine versor_image_metric GTest::gtest GTest::gtest_main)
  versor_set_warnings(${target})
  gtest_discover_tests(${target} DISCOVERY_MODE PRE_TEST PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}")
endfunction()

versor_add_gtest(versor_cpu_tests
  math/quaternion_test.cpp
  math/spatial_test.cpp
  math/dual_quaternion_test.cpp
  math/tangent_frame_test.cpp
  math/perspective_test.cpp
  math/quaternion_packing_test.cpp
  geometry/procedural_mesh_test.cpp
  geometry/mesh_test.cpp
  geometry/hemisphere_test.cpp
  geometry/tangent_generation_test.cpp
  tools/image_metric_test.cpp
  scene/gltf_import_test.cpp
  scene/vsr_format_test.cpp
  scene/gltf_bad_input_test.cpp
  scene/gltf_features_test.cpp
  scene/mikktspace_agreement_test.cpp
  scene/animation_test.cpp
  scene/animated_mirror_test.cpp)

versor_add_gtest(versor_gpu_tests
  gpu/context_test.cpp
  gpu/validation_test.cpp
  gpu/shader_test.cpp
  gpu/quat_parity_test.cpp
  render/offscreen_renderer_test.cpp
  render/frame_agreement_test.cpp
  render/deferred_test.cpp
  render/surface_bake_test.cpp
  render/skinning_test.cpp
  render/embedding_test.cpp
  render/renderer_test.cpp
  render/renderer_guarantee_test.cpp)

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
  add_test(NAME golden.${name}
           COMMAND ${CMAKE_COMMAND}
                   -DVIEW=$<TARGET_FILE:${program}> -DDIFF=$<TARGET_FILE:versor-diff>
                   -DNAME=${name} -DGOLDEN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/golden
                   -DOUTPUT_DIR=${VERSOR_GOLDEN_OUTPUT} "-DVIEW_ARGS=${args}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_test.cmake)
  set_tests_properties(golden.${name} PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}")
endfunction()
versor_add_golden(default_scene --scene default --size 320x240)
versor_add_golden(default_scene_tbn --scene default --size 320x240 --frame tbn)
versor_add_golden(default_scene_deferred --scene default --size 320x240 --pipeline deferred)
versor_add_golden(default_scene_deferred_tbn --scene default --size 320x240 --pipeline deferred --frame tbn)
versor_add_golden(lights64_deferred --scene lights64 --size 320x240 --pipeline deferred)
versor_add_golden(lights64_forward --scene lights64 --size 320x240)
# The twisting tube at the height of its twist: dual quaternions keep its girth, linear blending
# (the reference pipeline) pinches it.
versor_add_golden(tube_quat --scene tube --size 320x240 --time 2.0)
versor_add_golden(tube_tbn --scene tube --size 320x240 --time 2.0 --frame tbn)
versor_add_golden(tube_deferred --scene tube --size 320x240 --time 2.0 --pipeline deferred)
# The compositing embedding sample: the application's backdrop and panels with Versor's pictures.
versor_add_golden(embed_composite PROGRAM versor-embed-composite)
# The surface-baking sample: frames drawn from the torus' bake, forward and deferred.
versor_add_golden(surface_frames PROGRAM versor-surface-frames --size 320x240 --step 16 --bake-size 128)
versor_add_golden(surface_frames_deferred PROGRAM versor-surface-frames --size 320x240 --step 16
                  --bake-size 128 --pipeline deferred)

# Every shared model through both frames, and deferred, small; animated ones posed 0.75 s into their
# first animation (skinned ones skinned by the compute pass). A model missing from VERSOR_ASSETS fails its test.
if(DEFINED ENV{VERSOR_ASSETS})
  set(VERSOR_GOLDEN_ASSETS $ENV{VERSOR_ASSETS})
else()
  set(VERSOR_GOLDEN_ASSETS ${VERSOR_DEFAULT_ASSETS})
endif()
set(VERSOR_GOLDEN_MODELS
  Avocado/Avocado.gltf Box/Box.glb BoxTextured/BoxTextured.glb CesiumMan/CesiumMan.glb Duck/Duck.glb
  FlightHelmet/FlightHelmet.gltf Fox/Fox.glb MultiUVTest/MultiUVTest.glb NegativeScaleTest/NegativeScaleTest.glb
  NormalTangentMirrorTest/NormalTangentMirrorTest.glb NormalTangentTest/NormalTangentTest.glb
  OrientationTest/OrientationTest.glb RiggedFigure/RiggedFigure.glb RiggedSimple/RiggedSimple.glb
  SimpleMeshes/SimpleMeshes.gltf SimpleSkin/SimpleSkin.gltf Suzanne/Suzanne.gltf
  TextureCoordinateTest/TextureCoordinateTest.glb WaterBottle/WaterBottle.gltf)
foreach(model IN LISTS VERSOR_GOLDEN_MODELS)
  get_filename_component(stem ${model} NAME_WE)
  foreach(frame quat tbn)
    versor_add_golden(${stem}_${frame} ${VERSOR_GOLDEN_ASSETS}/${model} --size 200x150 --frame ${frame}
                      --time 0.75)
  endforeach()
  versor_add_golden(${stem}_deferred ${VERSOR_GOLDEN_ASSETS}/${model} --size 200x150 --pipeline deferred
                    --time 0.75)
endforeach()

# The programs answer --help and reject bad input with a clear message and exit status.
add_test(NAME cli.view_help COMMAND versor-view --help)
set_tests_properties(cli.view_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-view")
add_test(NAME cli.diff_help COMMAND versor-diff --help)
set_tests_properties(cli.diff_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-diff")
add_test(NAME cli.view_bad_size COMMAND versor-view --size 0x10)
set_tests_properties(cli.view_bad_size PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli.view_bad_size_message COMMAND versor-view --size 0x10)
set_tests_properties(cli.view_bad_size_message PROPERTIES PASS_REGULAR_EXPRESSION "--size wants WxH")
add_test(NAME cli.view_unknown_device COMMAND versor-view --device no-such-device --out unused.png)
set_tests_properties(cli.view_unknown_device PROPERTIES
  ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "no usable Vulkan device matches 'no-such-device'.*llvmpipe")
add_test(NAME cli.view_unwritable_output COMMAND versor-view --size 64x64 --out /proc/versor-test.png)
set_tests_properties(cli.view_unwritable_output PROPERTIES
  ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}" PASS_REGULAR_EXPRESSION "cannot write PNG /proc/versor-test.png")
add_test(NAME cli.diff_missing_file COMMAND versor-diff /nonexistent/a.png /nonexistent/b.png)
set_tests_properties(cli.diff_missing_file PROPERTIES
  PASS_REGULAR_EXPRESSION "cannot read image /nonexistent/a.png: no such file")

# The importer and .vsr fuzzers, built with clang in build-fuzz/ and run for a bounded time.
add_test(NAME fuzz.bounded COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run_fuzzers.sh 30
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(fuzz.bounded PROPERTIES TIMEOUT 900 RUN_SERIAL FALSE)

# The processed glTF that versor-convert writes passes the Khronos glTF validator.
add_test(NAME gltf_export.khronos_validator
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scene/gltf_export_validation.sh $<TARGET_FILE:versor-convert>
                 ${CMAKE_BINARY_DIR}/test-output/gltf-export)

# versor-convert's command line.
add_test(NAME cli.convert_help COMMAND versor-convert --help)
set_tests_properties(cli.convert_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-convert.*--stats-json")
add_test(NAME cli.convert_no_output COMMAND versor-convert ${VERSOR_DEFAULT_ASSETS}/Box/Box.glb)
set_tests_properties(cli.convert_no_output PROPERTIES PASS_REGULAR_EXPRESSION "needs an output")
add_test(NAME cli.convert_missing_input COMMAND versor-convert /nonexistent/in.gltf -o ${CMAKE_BINARY_DIR}/unused.vsr)
set_tests_properties(cli.convert_missing_input PROPERTIES PASS_REGULAR_EXPRESSION "/nonexistent/in.gltf: no such file")
add_test(NAME cli.convert_refuse_unrepresentable
         COMMAND versor-convert ${CMAKE_CURRENT_SOURCE_DIR}/scene/data/transforms_cameras_lights.gltf
                 --refuse-unrepresentable -o ${CMAKE_BINARY_DIR}/unused.vsr)
set_tests_properties(cli.convert_refuse_unrepresentable PROPERTIES
  PASS_REGULAR_EXPRESSION "node 'stretched': its transform has non-uniform scale")

# The interactive viewer in a window under Xvfb: start, frames, resize, minimise, quit.
add_test(NAME view.window_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/window_test.sh $<TARGET_FILE:versor-view>)
set_tests_properties(view.window_under_xvfb PROPERTIES ENVIRONMENT "VERSOR_DEVICE=lavapipe" TIMEOUT 300)
# The minimal embedding sample: the application's own instance, device and window, Versor drawing
# an animated model into its swapchain; the validation layer through the loader's environment.
add_test(NAME samples.embed_window_under_xvfb
         COMMAND xvfb-run -a -s "-screen 0 1280x1024x24 -nolisten tcp"
                 $<TARGET_FILE:versor-embed-window> ${VERSOR_GOLDEN_ASSETS}/CesiumMan/CesiumMan.glb --frames 20)
set_tests_properties(samples.embed_window_under_xvfb PROPERTIES
  ENVIRONMENT "VERSOR_DEVICE=lavapipe;VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation"
  PASS_REGULAR_EXPRESSION "rendered .* in an application's window"
  FAIL_REGULAR_EXPRESSION "Validation (Error|Warning)|VUID-" TIMEOUT 300)
add_test(NAME view.window_animation_under_xvfb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render/window_test.sh
         $<TARGET_FILE:versor-view> ${VERSOR_GOLDEN_ASSETS}/CesiumMan/CesiumMan.glb)
set_tests_properties(view.window_animation_under_xvfb PROPERTIES ENVIRONMENT "VERSOR_DEVICE=lavapipe" TIMEOUT 300)
add_test(NAME cli.bench_help COMMAND versor-bench --help)
set_tests_properties(cli.bench_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-bench")
# A short run of the frame benchmark, so that it keeps working (the numbers are not checked).
add_test(NAME bench.frames_short COMMAND versor-bench frames --size 160x120 --frames 2)
set_tests_properties(bench.frames_short PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "\\| FlightHelmet \\|")
add_test(NAME bench.skinning_short COMMAND versor-bench skinning --frames 1)
set_tests_properties(bench.skinning_short PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "\\| spatial [^|]*\\| 32 \\| 2048 \\| \\+50% \\|")
add_test(NAME bench.table_short COMMAND versor-bench table --short)
set_tests_properties(bench.table_short PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "\\| bones in 64 KiB of uniform storage \\|[^\n]*\\| 1\\.50 \\|" TIMEOUT 300)
add_test(NAME bench.lights_short COMMAND versor-bench lights --size 160x120 --frames 1 --lights 1,8)
set_tests_properties(bench.lights_short PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "\\| 9 \\|.*G-buffer bytes per pixel, depth included: quaternion 12")
# The surface-baking sample answers --help and refuses an instance that does not exist.
add_test(NAME cli.surface_frames_help COMMAND versor-surface-frames --help)
set_tests_properties(cli.surface_frames_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-surface-frames")
add_test(NAME cli.surface_frames_bad_instance COMMAND versor-surface-frames --instance 9 --out ${CMAKE_BINARY_DIR}/test-output/never.png)
set_tests_properties(cli.surface_frames_bad_instance PROPERTIES ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}"
  PASS_REGULAR_EXPRESSION "there is no instance 9")
add_test(NAME cli.view_bad_pipeline COMMAND versor-view --pipeline tiled)
set_tests_properties(cli.view_bad_pipeline PROPERTIES PASS_REGULAR_EXPRESSION "--pipeline wants forward or deferred")

# The installed package: an out-of-tree program finds it with find_package(Versor), links
# Versor::engine and renders a frame headless; the pkg-config file is checked too.
add_test(NAME install.out_of_tree_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_SOURCE_DIR} $<TARGET_FILE:versor-diff>)
set_tests_properties(install.out_of_tree_consumer PROPERTIES
  ENVIRONMENT "${VERSOR_TEST_ENVIRONMENT}" TIMEOUT 600 PASS_REGULAR_EXPRESSION "installed package OK")
# The embedding samples answer --help too.
add_test(NAME cli.embed_window_help COMMAND versor-embed-window --help)
set_tests_properties(cli.embed_window_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-embed-window")
add_test(NAME cli.embed_composite_help COMMAND versor-embed-composite --help)
set_tests_properties(cli.embed_composite_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: versor-embed-composite")
