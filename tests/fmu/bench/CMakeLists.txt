# The in-process host (fmu/bench): its columns and rows, its runs against the bundled master,
# and pk_contact in FMPy.
add_executable(monolithic_unit_tests monolithic_unit_test.cpp)
target_link_libraries(monolithic_unit_tests PRIVATE aerowrench_monolithic GTest::gtest_main)
target_compile_definitions(monolithic_unit_tests PRIVATE AEROWRENCH_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(monolithic_unit_tests aerowrench_systems)
gtest_discover_tests(monolithic_unit_tests TEST_PREFIX "bench." PROPERTIES TIMEOUT 60)

set(aw_bench_env
  "AW_COSIM=$<TARGET_FILE:aerowrench-cosim>;AW_MONOLITHIC=$<TARGET_FILE:aerowrench-monolithic>;AEROWRENCH_BUILD_DIR=${PROJECT_BINARY_DIR};AEROWRENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME bench.monolithic_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_monolithic.py)
set_tests_properties(bench.monolithic_pytest PROPERTIES TIMEOUT 300 ENVIRONMENT "${aw_bench_env}")
add_test(NAME bench.fmpy_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_fmpy_ssp.py)
set_tests_properties(bench.fmpy_pytest PROPERTIES TIMEOUT 300 ENVIRONMENT "${aw_bench_env}")
