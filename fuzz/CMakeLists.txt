# libFuzzer targets (HULK_BUILD_FUZZERS=ON, clang only). Each folder fuzz/<name>/ holds
#   fuzz_<name>.cpp   defines LLVMFuzzerTestOneInput
#   corpus/           seed inputs (committed)
#   regressions/      minimized inputs of past findings (committed)
# and becomes the binary fuzz_<name>, built with -fsanitize=fuzzer,address,undefined.
# ctest replays every corpus and regression file (test fuzz_replay_<name>, label "fuzz");
# fuzz/run.sh runs each fuzzer for a bounded time (what .ci/run does).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HULK_BUILD_FUZZERS needs clang++ (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}")
endif()
find_package(nlohmann_json 3 QUIET)

set(_hulk_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer
  -fno-sanitize-recover=all)
file(GLOB _fuzz_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/fuzz_*.cpp")
foreach(_src ${_fuzz_sources})
  get_filename_component(_stem "${_src}" NAME_WE)
  get_filename_component(_dir "${_src}" DIRECTORY)
  add_executable(${_stem} "${_src}")
  target_link_libraries(${_stem} PRIVATE hulk::hulk hulk_warnings)
  target_include_directories(${_stem} PRIVATE "${PROJECT_SOURCE_DIR}/examples/common")
  if(TARGET nlohmann_json::nlohmann_json)
    target_link_libraries(${_stem} PRIVATE nlohmann_json::nlohmann_json)
  endif()
  target_compile_options(${_stem} PRIVATE ${_hulk_fuzz_flags})
  target_link_options(${_stem} PRIVATE ${_hulk_fuzz_flags})
  target_compile_definitions(${_stem} PRIVATE HULK_ENABLE_ASSERTS)
  set_target_properties(${_stem} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
  add_test(NAME fuzz_replay_${_stem}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${_stem}> -DDIR=${_dir}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/replay.cmake")
  set_tests_properties(fuzz_replay_${_stem} PROPERTIES LABELS "fuzz")
endforeach()
