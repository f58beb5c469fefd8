find_package(nlohmann_json 3 REQUIRED)
hulk_example(compare main.cpp)
target_link_libraries(compare PRIVATE nlohmann_json::nlohmann_json)
if(TARGET hulk::cbc)
  target_link_libraries(compare PRIVATE hulk::cbc)
endif()
target_include_directories(compare PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common")
target_compile_definitions(compare PRIVATE HULK_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")

set(_expect "${CMAKE_CURRENT_SOURCE_DIR}/../milp_solve/expect_exit.cmake")
set(_scenarios "${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")

# All seven methods end to end on a small scenario (30 agents, 12 tasks), every run passing
# the whole-run checker; the table lists the seven rows next to the paper's.
add_test(NAME example_compare_small_all_methods
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0
    "-DEXPECT_STDOUT=Ours .*C-MILP-1 \\[hulk\\] .*C-MILP-2 \\[hulk\\] .*SAMP-1 .*SAMP-2 .*Inf-H .*Greedy .*checker: every run ok"
    -P ${_expect} $<TARGET_FILE:compare> ${_scenarios}/small.json --seeds 1 --quiet)
set(_compare_tests example_compare_small_all_methods)
if(TARGET hulk::cbc)
  add_test(NAME example_compare_small_c_milp_cbc
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0
      "-DEXPECT_STDOUT=C-MILP-1 \\[cbc\\] .*C-MILP-2 \\[cbc\\] .*checker: every run ok"
      -P ${_expect} $<TARGET_FILE:compare> ${_scenarios}/small.json --seeds 1 --quiet --backend cbc
      --methods c-milp-1,c-milp-2)
  list(APPEND _compare_tests example_compare_small_c_milp_cbc)
endif()
add_test(NAME example_compare_bad_method
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=unknown method 'milp'"
    -P ${_expect} $<TARGET_FILE:compare> --methods ours,milp)
list(APPEND _compare_tests example_compare_bad_method)
set_tests_properties(${_compare_tests} PROPERTIES LABELS "example")
# The end-to-end comparisons run in the Release stage; the sanitizer stage runs the
# baselines' unit tests instead (test_unit_baseline).
set_tests_properties(example_compare_small_all_methods PROPERTIES LABELS "example;long_example")
if(TARGET hulk::cbc)
  set_tests_properties(example_compare_small_c_milp_cbc PROPERTIES LABELS "example;long_example")
endif()
