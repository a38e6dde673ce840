add_executable(controller_tests
  allocator_test.cpp
  reference_test.cpp
  pose_controller_test.cpp
  hybrid_controller_test.cpp
  flight_controller_test.cpp
  integrator_state_test.cpp
  closed_loop_test.cpp
  min_norm_qp_test.cpp
  stability_margins_test.cpp
  fault_tolerant_allocator_test.cpp
)
target_link_libraries(controller_tests PRIVATE aerowrench::controller aerowrench_allocation_counter
  GTest::gtest_main)
target_link_libraries(controller_tests PRIVATE aerowrench_test_designs)
# min_norm_qp_test.cpp checks the library's internal QP directly.
target_include_directories(controller_tests PRIVATE ${PROJECT_SOURCE_DIR}/controller/src)
gtest_discover_tests(controller_tests DISCOVERY_TIMEOUT 60)
