# Command-line conventions shared by the programs (header only).
add_library(versor_cli INTERFACE)
target_include_directories(versor_cli INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/cli)

add_library(versor_image_metric STATIC image_metric/image_metric.cpp)
target_include_directories(versor_image_metric PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/image_metric)
target_link_libraries(versor_image_metric PUBLIC versor::engine)
versor_set_warnings(versor_image_metric)

add_executable(versor-diff versor-diff/main.cpp)
target_link_libraries(versor-diff PRIVATE versor_image_metric versor_cli)
versor_set_warnings(versor-diff)

add_executable(versor-convert versor-convert/main.cpp)
target_link_libraries(versor-convert PRIVATE versor_core versor_cli nlohmann_json::nlohmann_json)
versor_set_warnings(versor-convert)

find_package(benchmark CONFIG REQUIRED)
add_executable(versor-bench versor-bench/main.cpp versor-bench/measurements.cpp
                            versor-bench/table.cpp versor-bench/cpu_math.cpp versor-bench/plot.cpp
                            versor-bench/soak.cpp versor-bench/materials.cpp
                            versor-bench/shadows.cpp versor-bench/particles.cpp
                            versor-bench/fur.cpp versor-bench/culling.cpp
                            versor-bench/gltf_files.cpp versor-bench/vertex_formats.cpp)
target_link_libraries(versor-bench PRIVATE versor::engine versor_cli benchmark::benchmark)
target_compile_definitions(versor-bench PRIVATE VERSOR_DEFAULT_ASSETS="${CMAKE_SOURCE_DIR}/../shared/assets/gltf")
versor_set_warnings(versor-bench)

# Preloaded under lavapipe, counts the shaders the driver compiles (tools/compile-counter).
add_library(versor_compile_counter MODULE compile-counter/compile_counter.cpp)
target_link_libraries(versor_compile_counter PRIVATE ${CMAKE_DL_LIBS})
versor_set_warnings(versor_compile_counter)
