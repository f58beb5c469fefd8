# Each example lives in its own folder with a CMakeLists.txt that calls hulk_example() and
# registers its ctest runs (label "example"; the paper scenario also gets "main_example").
# Binaries land in <build>/examples/<name>; the folders' own build trees go to
# <build>/examples/_build/<name> so that the two never share a path.
# HULK_SKIP_EXAMPLES (a list of folder names) leaves examples out. The sanitize preset skips
# two to keep CI short: scalability (its runs are all long ones, which that stage skips
# anyway) and milp_generate (a file generator; its runs and bench_milp's use of its families
# stay in the Release stage).
set(HULK_SKIP_EXAMPLES "" CACHE STRING "Example folders not to build (a ;-list)")
file(GLOB _example_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(_dir ${_example_dirs})
  get_filename_component(_name "${_dir}" NAME)
  if(IS_DIRECTORY "${_dir}" AND EXISTS "${_dir}/CMakeLists.txt" AND NOT _name IN_LIST HULK_SKIP_EXAMPLES)
    add_subdirectory("${_dir}" "${CMAKE_CURRENT_BINARY_DIR}/_build/${_name}")
  endif()
endforeach()
