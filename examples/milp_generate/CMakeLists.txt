hulk_example(milp_generate main.cpp)
target_include_directories(milp_generate PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common")

# The small members of every family; the fixed seed gives fixed sizes.
add_test(NAME example_milp_generate_small
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0
    "-DEXPECT_STDOUT=lp_dense_050x050_s1\\.mps 50 50\n.*setcover_020x040_s1\\.mps 20 40\nassign_r12_k3_s1\\.mps 55 37\n$"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/../milp_solve/expect_exit.cmake
    $<TARGET_FILE:milp_generate> ${CMAKE_CURRENT_BINARY_DIR}/instances --seed 1 --max-size 60)
set_tests_properties(example_milp_generate_small PROPERTIES LABELS "example")

# A generated instance goes through milp_solve (the knapsack's optimum, 568, agrees with cbc).
add_test(NAME example_milp_generate_then_solve
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=0 "-DEXPECT_STDOUT=^status: optimal\nobjective: 568\n"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/../milp_solve/expect_exit.cmake
    $<TARGET_FILE:milp_solve> ${CMAKE_CURRENT_BINARY_DIR}/instances/knapsack_020_s1.mps)
set_tests_properties(example_milp_generate_then_solve PROPERTIES LABELS "example"
  DEPENDS example_milp_generate_small)
