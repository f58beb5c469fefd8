find_package(GTest REQUIRED)

# Unit and property tests: one binary per module folder, e.g. tests/unit/milp/*.cpp ->
# test_unit_milp. Adding a module means adding a folder.
set(_hulk_sanitize_at_O0 test_unit_assign test_unit_core test_unit_ltl test_unit_scenario
  test_unit_sim test_unit_task test_unit_team test_property_assign test_property_ltl
  test_property_task)
foreach(_kind unit property)
  file(GLOB _module_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${_kind}/*")
  foreach(_dir ${_module_dirs})
    if(IS_DIRECTORY "${_dir}")
      get_filename_component(_module "${_dir}" NAME)
      set(_name "test_${_kind}_${_module}")
      hulk_module_binary(${_name} "${_dir}" "${CMAKE_CURRENT_BINARY_DIR}" GTest::gtest GTest::gtest_main)
      if(TARGET ${_name})
        target_compile_definitions(${_name} PRIVATE
          HULK_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
          # Under ASan + UBSan (-O1, ~30x slower) the slowest randomized tests run the same
          # code paths on a quarter of their cases; the Release run keeps every case.
          HULK_TEST_CASE_DIVISOR=$<IF:$<BOOL:${HULK_SANITIZE}>,4,1>)
        # Under the sanitizers, binaries that run in seconds are built at -O0 (half the
        # compile time of -O1); the slow ones (fleet, coordinate, milp, baseline and their
        # property tests) keep -O1 so that their sanitized runs stay short.
        if(HULK_SANITIZE AND _name IN_LIST _hulk_sanitize_at_O0)
          target_compile_options(${_name} PRIVATE -O0)
        endif()
        add_test(NAME ${_name} COMMAND ${_name})
        set_tests_properties(${_name} PROPERTIES LABELS "${_kind};${_module}")
      endif()
    endif()
  endforeach()
endforeach()

# The cbc backend's tests in test_unit_milp (backend_test.cpp, guarded by HULK_HAVE_CBC).
# With HULK_WITH_CBC=ON they must not vanish: HULK_EXPECT_CBC makes a test fail without cbc.
if(TARGET test_unit_milp)
  if(TARGET hulk::cbc)
    target_link_libraries(test_unit_milp PRIVATE hulk::cbc)
  endif()
  if(HULK_WITH_CBC STREQUAL "ON")
    target_compile_definitions(test_unit_milp PRIVATE HULK_EXPECT_CBC=1)
  endif()
endif()

# Concept static_asserts: compiling is the test.
file(GLOB _static_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/static/*.cpp")
if(_static_sources)
  add_library(test_static OBJECT ${_static_sources})
  target_link_libraries(test_static PRIVATE hulk_dev)
  set_target_properties(test_static PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(HULK_SANITIZE)
    target_compile_options(test_static PRIVATE -O0)  # compiling is the test
  endif()
endif()

# Compile-fail tests: each file is one misuse; its first line `// expect: <regex>` names the
# diagnostic that must appear. The targets are outside `all`; ctest builds each and expects
# the build to fail with that message.
file(GLOB _fail_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/*.cpp")
foreach(_src ${_fail_sources})
  get_filename_component(_stem "${_src}" NAME_WE)
  set(_target "compile_fail_${_stem}")
  add_library(${_target} OBJECT EXCLUDE_FROM_ALL "${_src}")
  target_link_libraries(${_target} PRIVATE hulk::hulk)
  file(STRINGS "${_src}" _expect_line LIMIT_COUNT 1 REGEX "^// expect: ")
  string(REGEX REPLACE "^// expect: " "" _expect "${_expect_line}")
  add_test(NAME ${_target}
    COMMAND ${CMAKE_COMMAND} --build "${PROJECT_BINARY_DIR}" --target ${_target} --config $<CONFIG>)
  set_tests_properties(${_target} PROPERTIES LABELS "compile_fail" PASS_REGULAR_EXPRESSION "${_expect}")
endforeach()

# Two translation units including every header: catches missing `inline` and ODR breaks.
add_executable(test_link link/main.cpp link/other.cpp)
target_link_libraries(test_link PRIVATE hulk_dev)
if(HULK_SANITIZE)
  target_compile_options(test_link PRIVATE -O0)  # compiling and linking is the test
endif()
set_target_properties(test_link PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME test_link COMMAND test_link)
set_tests_properties(test_link PROPERTIES LABELS "link")

if(HULK_BUILD_PACKAGE_TESTS)
  add_subdirectory(package)
endif()

# The module graph's include rules (one-way dependencies).
add_test(NAME include_rules COMMAND ${CMAKE_COMMAND} -P "${CMAKE_CURRENT_SOURCE_DIR}/include_rules.cmake")
set_tests_properties(include_rules PROPERTIES LABELS "static")
add_subdirectory(catalogue)
