cmake_minimum_required(VERSION 3.25)
# Semantic version: the API in engine/include/versor/ is 0.x, free to change between minor versions.
project(Versor VERSION 0.6.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every program lands in build/bin so that tests, scripts and users find them in one place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(VERSOR_BUILD_TESTS "Build the test suite" ON)
option(VERSOR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VERSOR_FUZZ "Build the libFuzzer targets (clang only)" OFF)

if(VERSOR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VERSOR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VERSOR_FUZZ needs clang (use the `fuzz` preset)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan 1.3 REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(glfw3 CONFIG REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
find_package(meshoptimizer CONFIG REQUIRED)  # EXT_/KHR_meshopt_compression
find_package(draco CONFIG REQUIRED)          # KHR_draco_mesh_compression
find_package(PkgConfig REQUIRED)
pkg_check_modules(WEBP REQUIRED IMPORTED_TARGET libwebp)  # EXT_texture_webp
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_library(STB_LIBRARY stb REQUIRED)  # Debian's libstb ships the implementations
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
find_program(SPIRV_VAL spirv-val REQUIRED)

include(cmake/VersorWarnings.cmake)
include(cmake/VersorShaders.cmake)

add_subdirectory(shaders)
add_subdirectory(engine)
include(cmake/VersorInstall.cmake)
add_subdirectory(tools)
add_subdirectory(samples)

if(VERSOR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERSOR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# `cmake --build build --target format` keeps the tree formatted with the repository's .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE VERSOR_FORMAT_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/engine/*.h ${CMAKE_SOURCE_DIR}/engine/*.cpp
       ${CMAKE_SOURCE_DIR}/tools/*.h ${CMAKE_SOURCE_DIR}/tools/*.cpp
       ${CMAKE_SOURCE_DIR}/samples/*.cpp ${CMAKE_SOURCE_DIR}/tests/*.h ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_custom_target(format COMMAND ${CLANG_FORMAT} -i ${VERSOR_FORMAT_SOURCES}
                    COMMENT "Formatting sources with clang-format")
endif()
