# fmi2/: the standard's headers and the FMI vocabulary; glue/: the generic FMU glue and
# packaging; master/: the generic FMI/SSP master (these three build alone: a test checks).
# drone/: this project's drone parts (design parameter and packaging, drone telemetry), used
# by the two FMU adapters, the master's executable, the systems and the benchmark host.
foreach(part fmi2 glue master drone plant_fmu controller_fmu systems bench)
  add_subdirectory(${part})
endforeach()
