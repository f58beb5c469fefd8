hulk_example(milp_solve main.cpp)

set(_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(_expect "${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake")

# The main example: the 12-robot min-max subteam formation, optimum T = 5.7 (see the file);
# the printed value may differ from 5.7 by less than 1e-7 (solver tolerances).
add_test(NAME example_milp_solve_team_assignment
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0
    "-DEXPECT_STDOUT=^status: optimal\nobjective: 5\\.(7|70000000[0-9]*|6999999[0-9]*)\nnodes: [0-9]+\ntime_s: [0-9.e+-]+\n$"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/team_assignment.mps)
set_tests_properties(example_milp_solve_team_assignment PROPERTIES LABELS "example")

add_test(NAME example_milp_solve_time_limit
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=objective: 5\\.(7|70000000[0-9]*|6999999[0-9]*)\n"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/team_assignment.mps --time-limit 60)

add_test(NAME example_milp_solve_infeasible
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1 "-DEXPECT_STDOUT=^status: infeasible\nobjective: inf\n"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/infeasible.mps)

add_test(NAME example_milp_solve_malformed
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=line 7, column 17: unknown row 'c2'"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/malformed.mps)

add_test(NAME example_milp_solve_missing_file
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=cannot open"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/does_not_exist.mps)

add_test(NAME example_milp_solve_bad_arguments
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=positive number of seconds"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/team_assignment.mps --time-limit soon)

add_test(NAME example_milp_solve_no_arguments
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=usage: milp_solve"
    -P ${_expect} $<TARGET_FILE:milp_solve>)

set_tests_properties(example_milp_solve_time_limit example_milp_solve_infeasible
  example_milp_solve_malformed example_milp_solve_missing_file example_milp_solve_bad_arguments
  example_milp_solve_no_arguments PROPERTIES LABELS "example")

# Issue 12: badly scaled rows. These gave "optimal" -10 (violating the row, or not optimal)
# and, with integer columns, "infeasible"; optimal now means a point checked in the model's
# units.
foreach(_case "1e16;-4" "1e16_integer;-4" "1e-300;-14" "1e-300_integer;-14")
  list(GET _case 0 _name)
  list(GET _case 1 _optimum)
  add_test(NAME example_milp_solve_badly_scaled_${_name}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=^status: optimal\nobjective: ${_optimum}\n"
      -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/badly_scaled_${_name}.mps --no-presolve)
  set_tests_properties(example_milp_solve_badly_scaled_${_name} PROPERTIES LABELS "example")
endforeach()

# MARKER integer columns without bounds: binary by default (as CBC and GLPK read them), or
# [0, +inf) with --marker-integers nonnegative.
add_test(NAME example_milp_solve_marker_binary
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=^status: optimal\nobjective: -1\n"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/marker_integers.mps)
add_test(NAME example_milp_solve_marker_nonnegative
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=^status: optimal\nobjective: -4\n"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${_data}/marker_integers.mps --marker-integers nonnegative)
set_tests_properties(example_milp_solve_marker_binary example_milp_solve_marker_nonnegative
  PROPERTIES LABELS "example")

# A search stopped by its time limit prints its proven bound and gap (vpm2 is not closed in
# 0.3 s on any machine we know: about 20 s here).
add_test(NAME example_milp_solve_bound_at_limit
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=1
    "-DEXPECT_STDOUT=^status: time_limit\nobjective: ([0-9.e+-]+|nan)\nnodes: [0-9]+\ntime_s: [0-9.e+-]+\nbound: [0-9.e+-]+\ngap: ([0-9.e+-]+|inf)\n$"
    -P ${_expect} $<TARGET_FILE:milp_solve> ${PROJECT_SOURCE_DIR}/tests/data/milp_instances/vpm2.mps --time-limit 0.3)
set_tests_properties(example_milp_solve_bound_at_limit PROPERTIES LABELS "example")
