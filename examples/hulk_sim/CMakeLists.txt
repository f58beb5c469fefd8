find_package(nlohmann_json 3 REQUIRED)
hulk_example(hulk_sim main.cpp)
target_link_libraries(hulk_sim PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(hulk_sim PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common" "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(hulk_sim PRIVATE HULK_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")

set(_expect "${CMAKE_CURRENT_SOURCE_DIR}/../milp_solve/expect_exit.cmake")
set(_scenarios "${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")

# The main example: the paper's scenario (N = 80, 4 missions, 30 tasks, 492 subtasks) to the
# end, every task done, the whole-run checker passing over its trace.
add_test(NAME example_hulk_sim_paper
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0
    "-DEXPECT_STDOUT=response_time_s: [0-9.]+\nplan_time_mean_s: [0-9.]+\nplan_time_max_s: [0-9.]+\nlocal_plan_time_mean_s: [0-9.]+\nagents_T_W_X: [0-9.]+/[0-9.]+/[0-9.]+ \\(A [^)]*\\)\nsuccess_rate_pct: 100\\.0\nreplans: [0-9]+\nmissions_done: 4/4\n.*trace_check: ok"
    -P ${_expect} $<TARGET_FILE:hulk_sim> ${_scenarios}/paper.json --check)
set_tests_properties(example_hulk_sim_paper PROPERTIES LABELS "example;main_example")

# Other seeds of the paper scenario complete too (seed 2: the trace-hash run below).
foreach(_seed 3)
  add_test(NAME example_hulk_sim_paper_seed${_seed}
    COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=success_rate_pct: 100\\.0\n.*missions_done: 4/4\n.*trace_check: ok"
      -P ${_expect} $<TARGET_FILE:hulk_sim> ${_scenarios}/paper.json --seed ${_seed} --check)
endforeach()

# Failures (Table II): the larger fleets run to the end and report success; exit 0 when
# every task was done, 1 when some were left undone; the trace stays valid either way.
foreach(_case "scale120;0.05" "scale120;0.1" "scale150;0.05")
  list(GET _case 0 _file)
  list(GET _case 1 _alpha)
  add_test(NAME example_hulk_sim_${_file}_alpha${_alpha}
    COMMAND ${CMAKE_COMMAND} "-DEXPECT_EXIT=(0|1)" "-DEXPECT_STDOUT=success_rate_pct: [0-9.]+\n.*trace_check: ok"
      -P ${_expect} $<TARGET_FILE:hulk_sim> ${_scenarios}/${_file}.json --alpha ${_alpha} --check --quiet)
endforeach()

# Whole runs whose trace hashes CI compares between the g++ Release and the clang++
# ASan + UBSan builds (<build>/trace_hashes/*.txt): the paper scenario (seed 2) and the
# 150-agent fleet with failures (alpha = 0.1), both to the end, both under the sanitizers.
set(_hash_dir "${PROJECT_BINARY_DIR}/trace_hashes")
add_test(NAME example_hulk_sim_hash_paper_seed2
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hulk_sim> "-DARGS=${_scenarios}/paper.json;--seed;2;--check;--quiet"
    "-DEXPECT_STDOUT=success_rate_pct: 100\\.0\n.*missions_done: 4/4\n.*trace_check: ok"
    -DHASH_FILE=${_hash_dir}/paper_seed2.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/trace_hash.cmake)
add_test(NAME example_hulk_sim_hash_scale150_alpha0.1
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hulk_sim> "-DARGS=${_scenarios}/scale150.json;--alpha;0.1;--check;--quiet"
    "-DEXPECT_STDOUT=success_rate_pct: [0-9.]+\n.*trace_check: ok"
    -DHASH_FILE=${_hash_dir}/scale150_alpha0.1.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/trace_hash.cmake)
set_tests_properties(example_hulk_sim_hash_paper_seed2 example_hulk_sim_hash_scale150_alpha0.1
  PROPERTIES LABELS "example;trace_hash")

# Trace and drawings.
add_test(NAME example_hulk_sim_trace_and_svg
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hulk_sim> -DSCENARIO=${_scenarios}/paper.json
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/hulk_sim_out -P ${CMAKE_CURRENT_SOURCE_DIR}/outputs_check.cmake)

# Bad input: exit 2 with a message.
add_test(NAME example_hulk_sim_missing_file
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=cannot open"
    -P ${_expect} $<TARGET_FILE:hulk_sim> ${_scenarios}/does_not_exist.json)
add_test(NAME example_hulk_sim_bad_scenario
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=missions\\[0\\]"
    -P ${_expect} $<TARGET_FILE:hulk_sim> ${CMAKE_CURRENT_SOURCE_DIR}/../make_scenario/bad/proposition_not_in_formula.json)
add_test(NAME example_hulk_sim_bad_option
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=--alpha needs a number"
    -P ${_expect} $<TARGET_FILE:hulk_sim> --alpha lots)
# The larger fleets' runs are labelled long_example: the sanitizer stage skips them (the
# paper scenario and scale150 at alpha = 0.1 run there, above; these run in the Release stage).
set_tests_properties(example_hulk_sim_scale120_alpha0.05 example_hulk_sim_scale120_alpha0.1
  example_hulk_sim_scale150_alpha0.05 PROPERTIES LABELS "example;long_example")
set_tests_properties(example_hulk_sim_paper_seed3
  example_hulk_sim_trace_and_svg example_hulk_sim_missing_file example_hulk_sim_bad_scenario
  example_hulk_sim_bad_option PROPERTIES LABELS "example")
