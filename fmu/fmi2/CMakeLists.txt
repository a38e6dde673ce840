# The FMI 2.0 C headers (fmi2TypesPlatform.h, fmi2FunctionTypes.h, fmi2Functions.h), written
# from the FMI 2.0 standard, and the FMI vocabulary once (aerowrench/fmi2/*.hpp: variable
# attributes, call states and the settable rule, statuses, number formatting); used by the
# FMU glue, its generated variable tables and the bundled master.
add_library(aerowrench_fmi2_headers INTERFACE)
add_library(aerowrench::fmi2_headers ALIAS aerowrench_fmi2_headers)
target_include_directories(aerowrench_fmi2_headers INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
