# Fuzz targets (clang only: configure with the `fuzz` preset). Everything in this build is
# compiled with -fsanitize=fuzzer-no-link plus ASan and UBSan (see the top-level CMakeLists.txt).
foreach(target fuzz_gltf_import fuzz_vsr_load)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE versor_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
