# The ODE drone plant: linked into DronePlant.fmu, not part of the installed package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

add_library(aerowrench_plant
  src/plant_params.cpp
  src/model_errors.cpp
  src/random.cpp
  src/rotor_dynamics.cpp
  src/rotor_faults.cpp
  src/measurement_noise.cpp
  src/ft_sensor.cpp
  src/wall_contact.cpp
  src/ode_library.cpp
  src/plant_state_checks.cpp
  src/plant.cpp
)
add_library(aerowrench::plant ALIAS aerowrench_plant)
target_include_directories(aerowrench_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# ODE is linked dynamically (Debian's libode.a is not position-independent).
target_link_libraries(aerowrench_plant PUBLIC aerowrench::design_model Eigen3::Eigen
  PRIVATE PkgConfig::ODE)

if(AEROWRENCH_BUILD_BENCHMARKS)
  add_executable(plant_bench bench/plant_bench.cpp)
  target_link_libraries(plant_bench PRIVATE aerowrench::plant benchmark::benchmark)
  target_compile_definitions(plant_bench PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
