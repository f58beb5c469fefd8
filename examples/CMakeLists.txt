# Each example lives in its own folder with a CMakeLists.txt that calls hulk_example() and
# registers its ctest runs (label "example"; the paper scenario also gets "main_example").
# Binaries land in <build>/examples/<name>; the folders' own build trees go to
# <build>/examples/_build/<name> so that the two never share a path.
# HULK_SKIP_EXAMPLES (a list of folder names) leaves examples out. To keep CI short, the
# sanitize preset builds only the examples whose runs are the sanitized whole runs and the
# bad-input catalogue (hulk_sim, make_scenario, milp_solve, ltl_tool). The code the others
# drive runs under the sanitizers in the unit tests: the baselines of compare in
# test_unit_baseline's coordinator runs, the strategies of local_coordination in
# test_unit_coordinate; scalability's runs are all long ones, and milp_generate writes files.
set(HULK_SKIP_EXAMPLES "" CACHE STRING "Example folders not to build (a ;-list)")
file(GLOB _example_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_dir ${_example_dirs})
  get_filename_component(_name "${_dir}" NAME)
  if(IS_DIRECTORY "${_dir}" AND EXISTS "${_dir}/CMakeLists.txt" AND NOT _name IN_LIST HULK_SKIP_EXAMPLES)
    add_subdirectory("${_dir}" "${CMAKE_CURRENT_BINARY_DIR}/_build/${_name}")
  endif()
endforeach()
