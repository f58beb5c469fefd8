find_package(nlohmann_json 3 REQUIRED)

hulk_example(make_scenario main.cpp)
target_link_libraries(make_scenario PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(make_scenario PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common")

set(_tool $<TARGET_FILE:make_scenario>)
set(_check "${CMAKE_CURRENT_SOURCE_DIR}/../common/check_run.cmake")
set(_bad "${CMAKE_CURRENT_SOURCE_DIR}/bad")
set(_scenarios "${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")
set(_scratch "${CMAKE_CURRENT_BINARY_DIR}/scratch")

# make_scenario_check(<name> <exit> <stdout regex or ""> <stderr regex or ""> <args...>)
function(make_scenario_check name exit out err)
  set(_defs -DEXIT=${exit})
  if(NOT out STREQUAL "")
    list(APPEND _defs "-DOUT=${out}")
  endif()
  if(NOT err STREQUAL "")
    list(APPEND _defs "-DERR=${err}")
  endif()
  add_test(NAME example_make_scenario_${name} COMMAND ${CMAKE_COMMAND} ${_defs} -P ${_check} ${_tool} ${ARGN})
  set_tests_properties(example_make_scenario_${name} PROPERTIES LABELS "example")
endfunction()

# Generation, check and write-back give the same file; the same arguments the same file.
add_test(NAME example_make_scenario_round_trip
  COMMAND ${CMAKE_COMMAND} -DTOOL=${_tool} -DDIR=${_scratch}/round_trip
    "-DARGS=--agents;30;--missions;3;--seed;5;--name;small"
    "-DOUT=tasks: (18|21|24|27) .*agents: 30 [(]A 8, B 11, C 11[)].*missions: 3\n  mission_1: release 0 s, "
    -P ${CMAKE_CURRENT_SOURCE_DIR}/round_trip.cmake)
add_test(NAME example_make_scenario_round_trip_free_releases
  COMMAND ${CMAKE_COMMAND} -DTOOL=${_tool} -DDIR=${_scratch}/round_trip_free
    "-DARGS=--agents;12;--missions;2;--tasks;15;--seed;9;--free-releases"
    "-DOUT=tasks: 15 .*agents: 12 [(]A 3, B 5, C 4[)].*mission_1: release 0 s [(]drawn[)].*mission_2: release [0-9.]+ s [(]drawn[)]"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/round_trip.cmake)
set_tests_properties(example_make_scenario_round_trip example_make_scenario_round_trip_free_releases
  PROPERTIES LABELS "example")

# The shipped scenarios: their counts, and their generated_by commands reproduce them.
function(make_scenario_shipped name out)
  add_test(NAME example_make_scenario_shipped_${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=${_tool} -DFILE=${_scenarios}/${name}.json
      -DDIR=${_scratch}/shipped "-DOUT=${out}" -P ${CMAKE_CURRENT_SOURCE_DIR}/shipped.cmake)
  set_tests_properties(example_make_scenario_shipped_${name} PROPERTIES LABELS "example")
endfunction()
make_scenario_shipped(paper
  "tasks: 30 .*subtasks: 492\nagents: 80 [(]A 20, B 30, C 30[)]\nbases: 2\nmissions: 4\n")
make_scenario_shipped(scale120
  "tasks: 51 .*subtasks: 823\nagents: 120 [(]A 30, B 45, C 45[)]\nbases: 2\nmissions: 7\n")
make_scenario_shipped(scale150
  "tasks: 81 .*subtasks: 1307\nagents: 150 [(]A 38, B 56, C 56[)]\nbases: 2\nmissions: 11\n")

# A hand-written file with every optional key left out.
make_scenario_check(minimal 0
  "^name: minimal\nseed: 1\ntasks: 4 [(]delivery 2, surveillance 1, capture 1; 1 static_unknown, 1 dynamic_known[)]\nsubtasks: 5\nagents: 8 [(]A 2, B 3, C 3[)]\nbases: 2\nmissions: 2\n  first: release 0 s [(]drawn[)], 3 tasks, 4 subtasks\n  second: release [0-9.]+ s [(]drawn[)], 1 tasks, 1 subtasks\n$"
  "" --check ${CMAKE_CURRENT_SOURCE_DIR}/data/minimal.json)

# Bad files: exit 2, one line naming the file, the field and what is wrong.
make_scenario_check(bad_wrong_type 2 ""
  "wrong_type\\.json: missions\\[0\\]\\.tasks\\[1\\]\\.radius: expected a number, found the string \"3\"\n$"
  --check ${_bad}/wrong_type.json)
make_scenario_check(bad_unknown_key 2 ""
  "unknown_key\\.json: missions\\[0\\]\\.tasks\\[0\\]\\.subtasks\\[1\\]\\.requried: unknown key [(]expected required, action, location[)]\n$"
  --check ${_bad}/unknown_key.json)
make_scenario_check(bad_missing_field 2 ""
  "missing_field\\.json: missions\\[0\\]\\.tasks\\[2\\]\\.kind: missing [(]a required key[)]\n$"
  --check ${_bad}/missing_field.json)
make_scenario_check(bad_subtask_outside_region 2 ""
  "subtask_outside_region\\.json: missions\\[0\\]\\.tasks\\[0\\]\\.subtasks\\[1\\]\\.location: [(]12, 6[)] lies outside its task's region [(]center [(]8, 6[)], radius 3[)]\n$"
  --check ${_bad}/subtask_outside_region.json)
make_scenario_check(bad_proposition_not_in_formula 2 ""
  "proposition_not_in_formula\\.json: missions\\[0\\]\\.tasks\\[2\\]\\.name: 'cap_1' is not a proposition of the mission's formula\n$"
  --check ${_bad}/proposition_not_in_formula.json)
make_scenario_check(bad_not_co_safe 2 ""
  "not_co_safe\\.json: missions\\[1\\]\\.formula: column 1: 'G' is not syntactically co-safe"
  --check ${_bad}/not_co_safe.json)
make_scenario_check(bad_zero_required 2 ""
  "zero_required\\.json: missions\\[0\\]\\.tasks\\[0\\]\\.subtasks\\[0\\]\\.required: must be >= 1\n$"
  --check ${_bad}/zero_required.json)
make_scenario_check(bad_negative_count 2 ""
  "negative_count\\.json: fleet\\[2\\]\\.count: expected a non-negative integer, found -3\n$"
  --check ${_bad}/negative_count.json)
make_scenario_check(bad_duplicate_task_name 2 ""
  "duplicate_task_name\\.json: missions\\[1\\]\\.tasks\\[0\\]\\.name: 'del_1' is also the name of missions\\[0\\]\\.tasks\\[0\\]\n$"
  --check ${_bad}/duplicate_task_name.json)
make_scenario_check(bad_duplicate_key 2 ""
  "duplicate_key\\.json: missions\\[1\\]\\.release: duplicate key\n$"
  --check ${_bad}/duplicate_key.json)
make_scenario_check(bad_syntax_error 2 ""
  "syntax_error\\.json: not valid JSON: line 7, column [0-9]+: syntax error"
  --check ${_bad}/syntax_error.json)
make_scenario_check(missing_file 2 "" "does_not_exist\\.json: cannot open the file\n$"
  --check ${_bad}/does_not_exist.json)

# Bad arguments.
make_scenario_check(tasks_not_multiple_of_three 2 "" "tasks must be a multiple of 3"
  --agents 120 --missions 7 --tasks 50)
make_scenario_check(unknown_argument 2 "" "^make_scenario: unknown argument '--agnets'; usage:"
  --agnets 80)
make_scenario_check(seeds_without_search 2 "" "--seeds and --paired-first go with --closest-subtasks"
  --seeds 1:5)
make_scenario_check(closest_subtasks 0 "^seed [0-9]+: 6 tasks, [0-9]+ subtasks\n$" ""
  --closest-subtasks 95 --seeds 1:200 --paired-first 1 --agents 10 --missions 1 --tasks 6)
