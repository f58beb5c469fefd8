# Generation and check round trip. Usage:
#   cmake -DTOOL=<make_scenario> -DDIR=<scratch dir> -DOUT=<regex for --check's stdout>
#         -DARGS=<generation arguments, ;-separated> -P round_trip.cmake
# Generates a scenario, checks it (which also reads back what it writes) and writes it back;
# the rewritten file must equal the generated one byte for byte, and generating again with
# the same arguments must give the same file (determinism).
file(MAKE_DIRECTORY "${DIR}")
set(_a "${DIR}/generated.json")
set(_b "${DIR}/rewritten.json")
set(_c "${DIR}/generated_again.json")
foreach(_f ${_a} ${_b} ${_c})
  file(REMOVE "${_f}")
endforeach()
execute_process(COMMAND "${TOOL}" ${ARGS} --out "${_a}" RESULT_VARIABLE _rc ERROR_VARIABLE _err)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "generation failed (${_rc}): ${_err}")
endif()
execute_process(COMMAND "${TOOL}" --check "${_a}" --out "${_b}"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
message("${_out}${_err}")
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "check failed (${_rc})")
endif()
if(NOT "${_out}" MATCHES "${OUT}")
  message(FATAL_ERROR "check output does not match '${OUT}'")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${_a}" "${_b}" RESULT_VARIABLE _same)
if(NOT _same EQUAL 0)
  message(FATAL_ERROR "writing the file read back changed it: ${_a} vs ${_b}")
endif()
execute_process(COMMAND "${TOOL}" ${ARGS} --out "${_c}" RESULT_VARIABLE _rc)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${_a}" "${_c}" RESULT_VARIABLE _same)
if(NOT _rc EQUAL 0 OR NOT _same EQUAL 0)
  message(FATAL_ERROR "the same arguments gave a different file: ${_a} vs ${_c}")
endif()
