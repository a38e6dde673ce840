# The FMI vocabulary of fmu/fmi2 against values written from the standard.
add_executable(fmi2_vocabulary_test vocabulary_test.cpp)
target_link_libraries(fmi2_vocabulary_test PRIVATE aerowrench_fmi2_headers GTest::gtest_main)
gtest_discover_tests(fmi2_vocabulary_test TEST_PREFIX "fmi2.")
