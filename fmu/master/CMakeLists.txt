# The bundled co-simulation master (aerowrench-cosim), its LCM message types and the
# LCM log reader (aerowrench-lcm2csv).
find_package(PkgConfig REQUIRED)
pkg_check_modules(AW_LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(AW_PUGIXML REQUIRED IMPORTED_TARGET pugixml)
pkg_check_modules(AW_LCM REQUIRED IMPORTED_TARGET lcm)
find_program(AEROWRENCH_LCM_GEN lcm-gen REQUIRED)

# C code for the .lcm types, generated at build time.
set(aw_lcm_types signals_t drone_state_t)
set(aw_lcm_dir ${CMAKE_CURRENT_BINARY_DIR}/lcmtypes)
set(aw_lcm_sources)
set(aw_lcm_inputs)
foreach(type ${aw_lcm_types})
  list(APPEND aw_lcm_inputs ${CMAKE_CURRENT_SOURCE_DIR}/lcm/${type}.lcm)
  list(APPEND aw_lcm_sources ${aw_lcm_dir}/aerowrench_${type}.c ${aw_lcm_dir}/aerowrench_${type}.h)
endforeach()
add_custom_command(
  OUTPUT ${aw_lcm_sources}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${aw_lcm_dir}
  COMMAND ${AEROWRENCH_LCM_GEN} --c --c-cpath ${aw_lcm_dir} --c-hpath ${aw_lcm_dir} ${aw_lcm_inputs}
  DEPENDS ${aw_lcm_inputs}
  COMMENT "lcm-gen: aerowrench LCM types"
  VERBATIM)
add_library(aerowrench_lcmtypes STATIC ${aw_lcm_sources})
target_include_directories(aerowrench_lcmtypes PUBLIC ${aw_lcm_dir})
target_link_libraries(aerowrench_lcmtypes PUBLIC PkgConfig::AW_LCM)
# lcm-gen's C code is not -Wextra clean (unused parameters); it is generated, not ours.
target_compile_options(aerowrench_lcmtypes PRIVATE -Wno-unused-parameter)

add_library(aerowrench_cosim STATIC
  src/temp_dir.cpp
  src/zip_archive.cpp
  src/model_description.cpp
  src/fmu.cpp
  src/ssp_system.cpp
  src/output_path.cpp
  src/csv_writer.cpp
  src/lcm_log_file.cpp
  src/elf_check.cpp
  src/interrupt_signals.cpp
  src/progress_bar.cpp
  src/lcm_telemetry.cpp
  src/drone_state_telemetry.cpp
  src/master_options.cpp
  src/coupled_system.cpp
  src/stepping_scheme.cpp
  src/start_value.cpp
  src/cosim_master.cpp
  src/lcm_log_reader.cpp)
target_include_directories(aerowrench_cosim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(aerowrench_cosim
  PUBLIC aerowrench_fmi2_headers aerowrench_lcmtypes
  PRIVATE PkgConfig::AW_LIBZIP PkgConfig::AW_PUGIXML ${CMAKE_DL_LIBS})

add_executable(aerowrench-cosim src/main.cpp)
target_link_libraries(aerowrench-cosim PRIVATE aerowrench_cosim)

add_executable(aerowrench-lcm2csv src/lcm2csv_main.cpp)
target_link_libraries(aerowrench-lcm2csv PRIVATE aerowrench_cosim)

install(TARGETS aerowrench-cosim aerowrench-lcm2csv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
