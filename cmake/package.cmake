# package.cmake — the CMake package for snippet users (included by the top-level CMakeLists.txt).
# `cmake --install build --prefix P` puts the snippets in P/include/texfilter/ and
# P/share/texfilter/cmake/texfilter-config.cmake, so that a user's project can write
#   find_package(texfilter REQUIRED)                       # with CMAKE_PREFIX_PATH=P
#   texfilter_add_shaders(TARGET my_shaders SOURCES a.frag b.comp OUTPUT_DIR ${CMAKE_BINARY_DIR}/spirv)
# (see cmake/texfilter-config.cmake.in and docs/snippets.md). The package is architecture
# independent: GLSL snippets and a CMake function, no libraries.
include(CMakePackageConfigHelpers)

set(TEXFILTER_INSTALL_CMAKEDIR share/texfilter/cmake)
set(TEXFILTER_INSTALL_INCLUDEDIR include)
set(TEXFILTER_INSTALL_SHADERDIR share/texfilter/shaders)
set(TEXFILTER_INSTALL_BINDIR bin)

configure_package_config_file(
  ${CMAKE_CURRENT_LIST_DIR}/texfilter-config.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/texfilter-config.cmake
  INSTALL_DESTINATION ${TEXFILTER_INSTALL_CMAKEDIR}
  PATH_VARS TEXFILTER_INSTALL_INCLUDEDIR TEXFILTER_INSTALL_SHADERDIR TEXFILTER_INSTALL_BINDIR
  NO_CHECK_REQUIRED_COMPONENTS_MACRO)
write_basic_package_version_file(
  ${CMAKE_BINARY_DIR}/cmake/texfilter-config-version.cmake
  VERSION ${PROJECT_VERSION}
  COMPATIBILITY SameMinorVersion # 0.x: minor versions may change snippet signatures
  ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_BINARY_DIR}/cmake/texfilter-config.cmake
  ${CMAKE_BINARY_DIR}/cmake/texfilter-config-version.cmake
  DESTINATION ${TEXFILTER_INSTALL_CMAKEDIR}
  COMPONENT snippets)
