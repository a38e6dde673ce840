# DroneController.fmu: the thin adapter between the FMI glue and aerowrench::controller. The
# model (its binding tables and the adapter) is a library of its own, so that the in-process
# benchmark host (fmu/bench) runs the same code; the FMU adds the glue's entry points. Its first
# command is computed while initialising, from the inputs (the plant's initial sensors).
aerowrench_add_drone_fmu(DroneController
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DroneController.xml
  SOURCES src/fmu_entry.cpp
  LIBRARIES aerowrench_drone_controller_model
  INITIAL_OUTPUTS_READ_INPUTS)
add_library(aerowrench_drone_controller_model STATIC src/controller_binding.cpp
  src/controller_model.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/DroneController_variables.hpp)
target_include_directories(aerowrench_drone_controller_model
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(aerowrench_drone_controller_model
  PUBLIC aerowrench_fmu_glue_core aerowrench::controller aerowrench::fmu_design)
set_target_properties(aerowrench_drone_controller_model PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
