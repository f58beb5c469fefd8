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
