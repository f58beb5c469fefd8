# The catalogue of bad inputs: every cases/NAME.expect is one ctest (label "catalogue") that
# runs the user-facing tool it names on its input and compares the exit code and the one
# line on stderr exactly (run_case.cmake describes the format). A further test checks that
# README.md's table of these cases is the one readme_table.cmake makes from them.
if(NOT HULK_BUILD_EXAMPLES)
  return()
endif()

file(GLOB _cases CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cases/*.expect")
foreach(_case IN LISTS _cases)
  get_filename_component(_name "${_case}" NAME_WE)
  file(STRINGS "${_case}" _tool_line REGEX "^tool: ")
  string(REGEX REPLACE "^tool: " "" _tool "${_tool_line}")
  if(NOT _tool MATCHES "^(make_scenario|milp_solve|ltl_tool|hulk_sim)$")
    message(FATAL_ERROR "${_case}: tool must be make_scenario, milp_solve, ltl_tool or hulk_sim")
  endif()
  add_test(NAME catalogue_${_name}
    COMMAND ${CMAKE_COMMAND} -DCASE=${_case} -DTOOL=$<TARGET_FILE:${_tool}>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_case.cmake)
  set_tests_properties(catalogue_${_name} PROPERTIES LABELS "catalogue")
endforeach()

add_test(NAME catalogue_readme_table
  COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
    -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_table.cmake)
set_tests_properties(catalogue_readme_table PROPERTIES LABELS "catalogue")
