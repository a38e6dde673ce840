# The generic FMI 2.0 co-simulation glue, written once: call-sequence state machine, status,
# log categories, exception barrier, resource URIs, FMU states. Linked into each FMU's .so.
# The parts that do not need a model (unit-testable alone).
add_library(aerowrench_fmu_glue_core STATIC
  src/logger.cpp
  src/resource_uri.cpp
  src/value_store.cpp
)
target_include_directories(aerowrench_fmu_glue_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerowrench_fmu_glue_core PUBLIC aerowrench_fmi2_headers)
# The instance and the exported fmi2 functions: an object library, so that every FMU's .so
# contains all exported functions although the adapter references none of them. The adapter
# defines model_info() and create_model() (model.hpp).
add_library(aerowrench_fmu_glue OBJECT src/instance.cpp src/fmi2_exports.cpp)
add_library(aerowrench::fmu_glue ALIAS aerowrench_fmu_glue)
target_link_libraries(aerowrench_fmu_glue PUBLIC aerowrench_fmu_glue_core)
set_target_properties(aerowrench_fmu_glue aerowrench_fmu_glue_core PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

include(${CMAKE_CURRENT_SOURCE_DIR}/add_fmu.cmake)
