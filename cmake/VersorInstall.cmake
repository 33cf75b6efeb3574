# `cmake --install`: the libraries, the public headers (with the shared GPU struct headers they
# include), the compiled SPIR-V, a CMake package (find_package(Versor) -> Versor::engine) and a
# pkg-config file.
include(CMakePackageConfigHelpers)

install(TARGETS versor_core versor_engine EXPORT VersorTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${CMAKE_SOURCE_DIR}/engine/include/versor DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_BINARY_DIR}/engine/include/versor/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/versor)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/shaders/shared
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/versor-shaders)
install(DIRECTORY ${VERSOR_SHADER_OUTPUT_DIR}/ DESTINATION ${CMAKE_INSTALL_DATADIR}/versor/shaders
        FILES_MATCHING PATTERN "*.spv" PATTERN "CMakeFiles" EXCLUDE)

set(VERSOR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Versor)
install(EXPORT VersorTargets NAMESPACE Versor:: DESTINATION ${VERSOR_CMAKE_DIR})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/VersorConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/VersorConfig.cmake
                              INSTALL_DESTINATION ${VERSOR_CMAKE_DIR})
# 0.x: a minor version may break the API, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/VersorConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/VersorConfig.cmake ${CMAKE_BINARY_DIR}/VersorConfigVersion.cmake
        DESTINATION ${VERSOR_CMAKE_DIR})

file(RELATIVE_PATH VERSOR_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
configure_file(${CMAKE_SOURCE_DIR}/cmake/versor.pc.in ${CMAKE_BINARY_DIR}/versor.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/versor.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
