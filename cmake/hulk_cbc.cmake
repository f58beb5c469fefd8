# The optional COIN-OR cbc backend (include/hulk/milp/cbc.hpp).
#
# HULK_WITH_CBC: AUTO (default) uses cbc when pkg-config finds the `cbc` and `osi-clp`
# modules, ON fails the configure step when it does not, OFF never looks. When cbc is used,
# the INTERFACE target `hulk::cbc` (alias of `hulk_cbc`) links hulk and cbc's libraries
# (cbc's include directories come through an IMPORTED target, so they are SYSTEM and its
# headers' warnings stay out of our builds), defines HULK_HAVE_CBC=1 and owns the header set
# with cbc.hpp, so CMAKE_VERIFY_INTERFACE_HEADER_SETS checks that header against cbc. The
# library target `hulk` never needs cbc. Sets HULK_CBC_FOUND.
set(HULK_WITH_CBC AUTO CACHE STRING "Use the COIN-OR cbc MILP backend: AUTO, ON or OFF")
set_property(CACHE HULK_WITH_CBC PROPERTY STRINGS AUTO ON OFF)
string(TOUPPER "${HULK_WITH_CBC}" _hulk_with_cbc)
if(NOT _hulk_with_cbc MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "HULK_WITH_CBC must be AUTO, ON or OFF, not '${HULK_WITH_CBC}'")
endif()

set(HULK_CBC_FOUND FALSE)
if(NOT _hulk_with_cbc STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(HULK_CBC QUIET IMPORTED_TARGET cbc osi-clp)
  endif()
  if(HULK_CBC_FOUND)
    add_library(hulk_cbc INTERFACE)
    add_library(hulk::cbc ALIAS hulk_cbc)
    target_link_libraries(hulk_cbc INTERFACE hulk::hulk PkgConfig::HULK_CBC)
    target_compile_definitions(hulk_cbc INTERFACE HULK_HAVE_CBC=1)
    target_sources(hulk_cbc INTERFACE
      FILE_SET HEADERS BASE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include"
      FILES "${CMAKE_CURRENT_SOURCE_DIR}/include/hulk/milp/cbc.hpp")
    message(STATUS "hulk: cbc backend on (cbc ${HULK_CBC_cbc_VERSION}, osi-clp ${HULK_CBC_osi-clp_VERSION})")
  elseif(_hulk_with_cbc STREQUAL "ON")
    if(NOT PKG_CONFIG_FOUND)
      set(_why "pkg-config was not found")
    else()
      set(_why "pkg-config found no 'cbc' and 'osi-clp' modules")
    endif()
    message(FATAL_ERROR "HULK_WITH_CBC=ON but ${_why}. Install cbc (Debian/Ubuntu: "
      "apt-get install coinor-libcbc-dev pkg-config) or configure with -DHULK_WITH_CBC=AUTO or OFF.")
  else()
    message(STATUS "hulk: cbc backend off (pkg-config modules 'cbc' and 'osi-clp' not found)")
  endif()
endif()
