# DronePlant.fmu: the thin adapter between the FMI glue and aerowrench::plant. The model (its
# binding tables and the adapter) is a library of its own, so that the in-process benchmark
# host (fmu/bench) runs the same code; the FMU adds the glue's entry points.
aerowrench_add_drone_fmu(DronePlant
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DronePlant.xml
  SOURCES src/fmu_entry.cpp
  LIBRARIES aerowrench_drone_plant_model)
add_library(aerowrench_drone_plant_model STATIC src/plant_binding.cpp src/plant_model.cpp
  src/plant_state_io.cpp ${CMAKE_CURRENT_BINARY_DIR}/generated/DronePlant_variables.hpp)
target_include_directories(aerowrench_drone_plant_model
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(aerowrench_drone_plant_model
  PUBLIC aerowrench_fmu_glue_core aerowrench::plant aerowrench::fmu_design)
set_target_properties(aerowrench_drone_plant_model PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
