# FMI 2.0 glue, the two FMU adapters and packaging, and the bundled master.
foreach(part fmi2 glue plant_fmu controller_fmu master systems bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
