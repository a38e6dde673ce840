# DroneController.fmu: the thin adapter between the FMI glue and aerowrench::controller.
if(NOT TARGET aerowrench::controller)
  message(STATUS "aerowrench::controller is not available: DroneController.fmu is not built")
  return()
endif()
file(GLOB aerowrench_designs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/design/designs/*.json)
aerowrench_add_fmu(DroneController
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DroneController.xml
  SOURCES src/controller_model.cpp src/controller_parameters.cpp src/controller_io.cpp
  LIBRARIES aerowrench::controller aerowrench::fmu_design
  DESIGNS ${aerowrench_designs}
  DEFAULT_DESIGNS ${PROJECT_SOURCE_DIR}/design/designs/park_kim_optimised.json
                  ${PROJECT_SOURCE_DIR}/design/designs/park_kim_table1.json)
