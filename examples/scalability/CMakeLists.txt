find_package(nlohmann_json 3 REQUIRED)
hulk_example(scalability main.cpp)
target_link_libraries(scalability PRIVATE nlohmann_json::nlohmann_json)
if(TARGET hulk::cbc)
  target_link_libraries(scalability PRIVATE hulk::cbc)
endif()
target_include_directories(scalability PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../common")
target_compile_definitions(scalability PRIVATE HULK_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../scenarios")

# Table II itself (4 configurations x seeds) is run by hand (README); ctest checks the
# option handling only, since hulk_sim's tests already run each configuration once.
add_test(NAME example_scalability_bad_option
  COMMAND ${CMAKE_COMMAND} -DEXPECT_EXIT=2 "-DEXPECT_STDERR=--seeds needs a number"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/../milp_solve/expect_exit.cmake" $<TARGET_FILE:scalability> --seeds many)
set_tests_properties(example_scalability_bad_option PROPERTIES LABELS "example")
