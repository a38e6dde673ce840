# DronePlant.fmu: the thin adapter between the FMI glue and aerowrench::plant.
if(NOT TARGET aerowrench::plant)
  message(STATUS "aerowrench::plant is not available: DronePlant.fmu is not built")
  return()
endif()
file(GLOB aerowrench_designs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/design/designs/*.json)
aerowrench_add_fmu(DronePlant
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DronePlant.xml
  SOURCES src/plant_model.cpp src/plant_parameters.cpp src/plant_state_io.cpp
  LIBRARIES aerowrench::plant aerowrench::fmu_design
  DESIGNS ${aerowrench_designs}
  DEFAULT_DESIGNS ${PROJECT_SOURCE_DIR}/design/designs/park_kim_optimised.json
                  ${PROJECT_SOURCE_DIR}/design/designs/park_kim_table1.json)
