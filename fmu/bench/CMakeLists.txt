# aerowrench-monolithic: the DronePlant + DroneController systems run by calling the plant and
# controller libraries directly in one process, the reference of scripts/bench.
# Reuses the master's SSP, model-description and CSV code so that both read the same system
# and write the same text.
add_library(aerowrench_monolithic STATIC
  src/monolithic_loop.cpp
  src/library_parameters.cpp
  src/output_columns.cpp
  src/parameter_values.cpp)
target_include_directories(aerowrench_monolithic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aerowrench_monolithic PUBLIC
  aerowrench_cosim aerowrench::plant aerowrench::controller aerowrench::fmu_design)
add_executable(aerowrench-monolithic src/main.cpp)
target_link_libraries(aerowrench-monolithic PRIVATE aerowrench_monolithic)
