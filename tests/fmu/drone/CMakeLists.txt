# Unit tests of fmu/drone: the design parameter and the drone-state telemetry.
add_executable(drone_unit_tests design_parameter_test.cpp drone_state_telemetry_test.cpp)
target_link_libraries(drone_unit_tests PRIVATE aerowrench::fmu_design aerowrench_drone_telemetry
  GTest::gtest_main)
gtest_discover_tests(drone_unit_tests TEST_PREFIX "drone." PROPERTIES TIMEOUT 60)

add_test(NAME drone.cosim_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_cosim_drone.py)
set_tests_properties(drone.cosim_pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
  "AW_COSIM=$<TARGET_FILE:aerowrench-cosim>;AW_LCM2CSV=$<TARGET_FILE:aerowrench-lcm2csv>;AW_SYSTEMS=${PROJECT_BINARY_DIR}/systems")

add_test(NAME drone.design_switch_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_design_switch.py)
set_tests_properties(drone.design_switch_pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
  "AW_COSIM=$<TARGET_FILE:aerowrench-cosim>;AW_SYSTEMS=${PROJECT_BINARY_DIR}/systems;AEROWRENCH_BUILD_DIR=${PROJECT_BINARY_DIR}")
