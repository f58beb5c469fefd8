# Runs a fuzzer over every file in DIR/corpus and DIR/regressions (no mutation): each input
# must run without a crash, a sanitizer report, a leak or a timeout.
file(GLOB _inputs "${DIR}/corpus/*" "${DIR}/regressions/*")
list(LENGTH _inputs _count)
if(_count EQUAL 0)
  message(FATAL_ERROR "no inputs under ${DIR}/corpus or ${DIR}/regressions")
endif()
execute_process(COMMAND "${PROGRAM}" -timeout=20 -rss_limit_mb=2048 ${_inputs}
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} failed (${_rc}) on one of ${_count} inputs:\n${_out}${_err}")
endif()
message(STATUS "${_count} inputs replayed")
