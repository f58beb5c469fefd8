cmake_minimum_required(VERSION 3.24)

# The version lives in include/hulk/version.hpp; parse it so there is one source of truth.
file(READ "${CMAKE_CURRENT_SOURCE_DIR}/include/hulk/version.hpp" _hulk_version_header)
foreach(_part MAJOR MINOR PATCH)
  string(REGEX MATCH "#define HULK_VERSION_${_part} ([0-9]+)" _ "${_hulk_version_header}")
  set(_hulk_version_${_part} "${CMAKE_MATCH_1}")
endforeach()

project(hulk
  VERSION ${_hulk_version_MAJOR}.${_hulk_version_MINOR}.${_hulk_version_PATCH}
  DESCRIPTION "Hierarchical coordination of heterogeneous robot fleets under temporal-logic tasks"
  LANGUAGES CXX)

option(HULK_BUILD_TESTS "Build hulk's tests" ${PROJECT_IS_TOP_LEVEL})
option(HULK_BUILD_EXAMPLES "Build hulk's examples" ${PROJECT_IS_TOP_LEVEL})
option(HULK_BUILD_BENCHMARKS "Build hulk's benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(HULK_BUILD_PACKAGE_TESTS "Add the find_package/add_subdirectory consumer tests" ${PROJECT_IS_TOP_LEVEL})
option(HULK_SANITIZE "Build tests, examples and benchmarks with ASan + UBSan" OFF)
option(HULK_INSTALL "Generate hulk's install rules" ${PROJECT_IS_TOP_LEVEL})
option(HULK_BUILD_FUZZERS "Build hulk's libFuzzer targets (clang++ only; see fuzz/)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.71 REQUIRED)

# ---------------------------------------------------------------------------------------
# The library: header only.
add_library(hulk INTERFACE)
add_library(hulk::hulk ALIAS hulk)
target_compile_features(hulk INTERFACE cxx_std_20)
target_link_libraries(hulk INTERFACE Eigen3::Eigen Boost::headers)
file(GLOB_RECURSE _hulk_headers CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/include/hulk/*.hpp")
# cbc.hpp needs cbc: it belongs to the optional hulk::cbc target, never to hulk's own set
# (which CMAKE_VERIFY_INTERFACE_HEADER_SETS compiles without cbc).
set(_hulk_cbc_header "${CMAKE_CURRENT_SOURCE_DIR}/include/hulk/milp/cbc.hpp")
list(REMOVE_ITEM _hulk_headers "${_hulk_cbc_header}")
# Two header sets. HEADERS: the headers a user includes one by one, each of which
# CMAKE_VERIFY_INTERFACE_HEADER_SETS compiles on its own. internal: the umbrella headers
# (hulk/<module>.hpp, hulk/hulk.hpp: lists of includes of verified headers) and detail/
# headers (included only through a verified header); compiling these alone proves nothing
# the verified ones do not, and took a tenth of CI's build time. tests/link includes every
# header of both sets, twice.
set(_hulk_internal_headers ${_hulk_headers})
list(FILTER _hulk_internal_headers INCLUDE REGEX "/include/hulk/[a-z_]+\\.hpp$|/detail/")
list(REMOVE_ITEM _hulk_internal_headers "${CMAKE_CURRENT_SOURCE_DIR}/include/hulk/version.hpp")
list(REMOVE_ITEM _hulk_headers ${_hulk_internal_headers})
target_sources(hulk INTERFACE
  FILE_SET HEADERS BASE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include" FILES ${_hulk_headers}
  FILE_SET internal TYPE HEADERS BASE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include" FILES ${_hulk_internal_headers})
set_property(TARGET hulk PROPERTY INTERFACE_HEADER_SETS_TO_VERIFY HEADERS)

# The optional cbc backend: HULK_WITH_CBC (AUTO, ON, OFF) and the target hulk::cbc.
include(cmake/hulk_cbc.cmake)

# ---------------------------------------------------------------------------------------
# Development targets (not exported).
if(HULK_BUILD_TESTS OR HULK_BUILD_EXAMPLES OR HULK_BUILD_BENCHMARKS OR HULK_BUILD_FUZZERS)
  include(cmake/hulk_dev.cmake)
endif()

if(HULK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HULK_BUILD_EXAMPLES)
  if(NOT HULK_BUILD_TESTS)
    enable_testing()
  endif()
  add_subdirectory(examples)
endif()
if(HULK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(HULK_BUILD_FUZZERS)
  enable_testing()
  add_subdirectory(fuzz)
endif()

# ---------------------------------------------------------------------------------------
# Install and export.
if(HULK_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(HULK_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/cmake/hulk")
  install(TARGETS hulk EXPORT hulkTargets FILE_SET HEADERS FILE_SET internal)
  # cbc.hpp is installed with the other headers; a consumer that includes it links cbc
  # itself (hulk::cbc is a build-tree target, not exported).
  install(FILES "${_hulk_cbc_header}" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/hulk/milp")
  install(EXPORT hulkTargets NAMESPACE hulk:: DESTINATION "${HULK_CMAKE_INSTALL_DIR}")
  configure_package_config_file(cmake/hulkConfig.cmake.in
    "${PROJECT_BINARY_DIR}/hulkConfig.cmake"
    INSTALL_DESTINATION "${HULK_CMAKE_INSTALL_DIR}")
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/hulkConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/hulkConfig.cmake" "${PROJECT_BINARY_DIR}/hulkConfigVersion.cmake"
    DESTINATION "${HULK_CMAKE_INSTALL_DIR}")
  install(FILES LICENSE README.md DESTINATION "${CMAKE_INSTALL_DOCDIR}")
endif()
