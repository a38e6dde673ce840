add_executable(design_model_tests
  design_io_test.cpp
  design_fingerprint_test.cpp
  allocation_matrix_test.cpp
  reference_designs_test.cpp
)
target_link_libraries(design_model_tests PRIVATE aerowrench::design_model aerowrench_test_designs
  GTest::gtest_main)
gtest_discover_tests(design_model_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(wrench)
add_subdirectory(optimise)
