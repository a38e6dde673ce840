find_package(Threads REQUIRED)
add_executable(plant_tests
  rigid_body_test.cpp
  model_errors_test.cpp
  rotor_dynamics_test.cpp
  rotor_faults_test.cpp
  contact_test.cpp
  noise_test.cpp
  determinism_test.cpp
  plant_params_test.cpp
  no_allocation_test.cpp
  time_stepping_test.cpp
  state_checks_test.cpp
  ode_handlers_test.cpp
)
target_link_libraries(plant_tests PRIVATE aerowrench::plant aerowrench_allocation_counter GTest::gtest_main
  Threads::Threads)
target_link_libraries(plant_tests PRIVATE aerowrench_test_designs)
# ode_handlers_test calls ODE and the plant's OdeLibrary (plant/src) directly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
target_include_directories(plant_tests PRIVATE ${PROJECT_SOURCE_DIR}/plant/src)
target_link_libraries(plant_tests PRIVATE PkgConfig::ODE)
gtest_discover_tests(plant_tests DISCOVERY_TIMEOUT 60)
