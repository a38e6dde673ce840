# DronePlant.fmu: the thin adapter between the FMI glue and aerowrench::plant.
if(NOT TARGET aerowrench::plant)
  message(STATUS "aerowrench::plant is not available: DronePlant.fmu is not built")
  return()
endif()
aerowrench_add_fmu(DronePlant
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DronePlant.xml
  SOURCES src/plant_model.cpp src/plant_parameters.cpp src/plant_state_io.cpp
  LIBRARIES aerowrench::plant aerowrench::fmu_design
  DESIGNS ${AEROWRENCH_FMU_DESIGNS}
  DEFAULT_DESIGNS ${AEROWRENCH_FMU_DEFAULT_DESIGNS})
