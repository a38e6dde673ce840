# aerowrench-monolithic: a system of DronePlant and DroneController components run in one
# process through the FMUs' own models (no FMI), the reference of scripts/bench. Reuses the
# master's SSP, model-description and CSV code so that both read the same system and write
# the same text.
add_library(aerowrench_monolithic STATIC src/monolithic_loop.cpp)
target_include_directories(aerowrench_monolithic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aerowrench_monolithic PUBLIC
  aerowrench_cosim aerowrench_drone_plant_model aerowrench_drone_controller_model)
add_executable(aerowrench-monolithic src/main.cpp)
target_link_libraries(aerowrench-monolithic PRIVATE aerowrench_monolithic)
