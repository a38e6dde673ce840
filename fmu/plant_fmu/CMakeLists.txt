# DronePlant.fmu: the thin adapter between the FMI glue and aerowrench::plant.
aerowrench_add_drone_fmu(DronePlant
  XML ${PROJECT_SOURCE_DIR}/modelDescription/DronePlant.xml
  SOURCES src/plant_model.cpp src/plant_parameters.cpp src/plant_state_io.cpp
  LIBRARIES aerowrench::plant aerowrench::fmu_design)
