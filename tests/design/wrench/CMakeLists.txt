add_executable(design_wrench_tests wrench_sets_test.cpp)
target_link_libraries(design_wrench_tests PRIVATE aerowrench::wrench_sets aerowrench_test_designs
  GTest::gtest_main)
target_include_directories(design_wrench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(design_wrench_tests DISCOVERY_TIMEOUT 60)
