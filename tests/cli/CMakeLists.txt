add_executable(cli_unit_tests did_you_mean_test.cpp)
target_link_libraries(cli_unit_tests PRIVATE aerowrench_cli GTest::gtest_main)
gtest_discover_tests(cli_unit_tests TEST_PREFIX "cli." PROPERTIES TIMEOUT 60)
