add_executable(design_optimise_tests optimise_test.cpp tognon_test.cpp config_limits_test.cpp
  parallel_multistart_test.cpp rotor_failures_test.cpp analyze_test.cpp tool_help_test.cpp
  progress_line_test.cpp)
target_link_libraries(design_optimise_tests PRIVATE aerowrench::optimise aerowrench_test_designs
  GTest::gtest_main)
target_compile_definitions(design_optimise_tests PRIVATE
  AEROWRENCH_DESIGN_TOOL="$<TARGET_FILE:aerowrench-design>")
add_dependencies(design_optimise_tests aerowrench-design)
gtest_discover_tests(design_optimise_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# The progress line on a terminal (a pty) and its absence elsewhere.
add_test(NAME design.progress_tty
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/test_progress_tty.py)
set_tests_properties(design.progress_tty PROPERTIES TIMEOUT 600
  ENVIRONMENT "AEROWRENCH_DESIGN_TOOL=$<TARGET_FILE:aerowrench-design>")
