# Runs one case of the bad-input catalogue and compares what the tool does with what the
# case's .expect file says, exactly. Usage:
#   cmake -DCASE=<cases/NAME.expect> -DTOOL=<path of the tool the case names> -P run_case.cmake
#
# A .expect file holds one "key: value" per line:
#   about: what is wrong with the input (the README table's first column)
#   tool: make_scenario | milp_solve | ltl_tool | hulk_sim
#   arg: one command-line argument (repeated, in order; input files by their name in cases/)
#   exit: the exit code
#   stderr: the one line the tool writes to stderr, without its newline
# The tool runs in cases/, so file names in its messages are as short as in the .expect
# file. Its stdout must be empty (every case is an input the tool refuses).
include("${CMAKE_CURRENT_LIST_DIR}/read_case.cmake")
if(NOT DEFINED CASE OR NOT DEFINED TOOL)
  message(FATAL_ERROR "run_case.cmake needs -DCASE=<file.expect> -DTOOL=<program>")
endif()
hulk_read_case("${CASE}" _case)
get_filename_component(_dir "${CASE}" DIRECTORY)
execute_process(COMMAND "${TOOL}" ${_case_args} WORKING_DIRECTORY "${_dir}"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
set(_failed FALSE)
if(NOT "${_rc}" STREQUAL "${_case_exit}")
  message(SEND_ERROR "exit code '${_rc}', expected ${_case_exit}")
  set(_failed TRUE)
endif()
if(NOT "${_err}" STREQUAL "${_case_stderr}\n")
  message(SEND_ERROR "stderr differs.\n  got:      ${_err}  expected: ${_case_stderr}")
  set(_failed TRUE)
endif()
if(NOT "${_out}" STREQUAL "")
  message(SEND_ERROR "stdout must be empty, got: ${_out}")
  set(_failed TRUE)
endif()
if(NOT _failed)
  message(STATUS "${_case_tool} ${_case_command}: exit ${_rc}, ${_err}")
endif()
