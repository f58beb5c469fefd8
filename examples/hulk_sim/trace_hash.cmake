# Runs hulk_sim and keeps the trace hash it prints, for CI to compare across builds:
#   cmake -DPROGRAM=<hulk_sim> -DARGS=<;-list> -DEXPECT_STDOUT=<regex> -DHASH_FILE=<file>
#         -P trace_hash.cmake
# Fails unless hulk_sim exits 0 or 1 (1: tasks left undone after failures), its stdout
# matches EXPECT_STDOUT, and it printed a trace_hash line; writes that hash to HASH_FILE.
execute_process(COMMAND "${PROGRAM}" ${ARGS} RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message("${_out}${_err}")
if(NOT _rc MATCHES "^(0|1)$")
  message(FATAL_ERROR "hulk_sim exited ${_rc}")
endif()
if(NOT _out MATCHES "${EXPECT_STDOUT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT_STDOUT}'")
endif()
if(NOT _out MATCHES "trace_hash: ([0-9a-f]+)")
  message(FATAL_ERROR "no trace_hash line")
endif()
file(WRITE "${HASH_FILE}" "${CMAKE_MATCH_1}\n")
