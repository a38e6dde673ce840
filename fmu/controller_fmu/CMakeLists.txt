# DroneController.fmu: the thin adapter between the FMI glue and aerowrench::controller.
aerowrench_add_drone_fmu(DroneController
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DroneController.xml
  SOURCES src/controller_model.cpp src/controller_parameters.cpp src/controller_io.cpp
  LIBRARIES aerowrench::controller aerowrench::fmu_design)
