# DroneController.fmu: the thin adapter between the FMI glue and aerowrench::controller.
if(NOT TARGET aerowrench::controller)
  message(STATUS "aerowrench::controller is not available: DroneController.fmu is not built")
  return()
endif()
aerowrench_add_fmu(DroneController
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DroneController.xml
  SOURCES src/controller_model.cpp src/controller_parameters.cpp src/controller_io.cpp
  LIBRARIES aerowrench::controller aerowrench::fmu_design
  DESIGNS ${AEROWRENCH_FMU_DESIGNS}
  DEFAULT_DESIGNS ${AEROWRENCH_FMU_DEFAULT_DESIGNS})
