# The bundled co-simulation master (aerowrench-cosim), its LCM message type and the LCM log
# reader (aerowrench-lcm2csv). Generic: telemetry plug-ins (telemetry_plugin.hpp) link
# themselves into aerowrench-cosim from their own folders. Both tools' command lines are CLI11
# parsers with did-you-mean suggestions (aerowrench_cli: cli/ at the repository root).
find_package(PkgConfig REQUIRED)
pkg_check_modules(AW_LIBZIP REQUIRED IMPORTED_TARGET libzip)
pkg_check_modules(AW_PUGIXML REQUIRED IMPORTED_TARGET pugixml)
pkg_check_modules(AW_LCM REQUIRED IMPORTED_TARGET GLOBAL lcm)
# lcm-gen from the library's prefix first (only there), else from PATH: PyPI's lcm wheel puts
# another release's on PATH.
find_program(AEROWRENCH_LCM_GEN lcm-gen PATHS ${AW_LCM_PREFIX}/bin NO_DEFAULT_PATH)
find_program(AEROWRENCH_LCM_GEN lcm-gen REQUIRED)
include(lcm_versions.cmake)
aerowrench_check_lcm_versions(${AW_LCM_INCLUDEDIR} ${AW_LCM_VERSION} ${AEROWRENCH_LCM_GEN})

# lcm-gen's Python types of every aerowrench_add_lcm_types call: <dir>/aerowrench/<type>.py, the
# module `aerowrench.<type>` (the .lcm files' package is aerowrench). lcm-gen also adds each type
# to <dir>/aerowrench/__init__.py, which is not installed: the installed folder is a namespace
# package, beside or without the Python package aerowrench.
set(AEROWRENCH_LCM_PYTHON_DIR ${CMAKE_BINARY_DIR}/lcm_python CACHE INTERNAL "")

# aerowrench_add_lcm_types(<target> <.lcm files>): a static library of lcm-gen's C code for
# the types, generated at build time, with its headers on the include path; their Python types
# in AEROWRENCH_LCM_PYTHON_DIR, installed with the .lcm files.
function(aerowrench_add_lcm_types target)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${target})
  set(python_dir ${AEROWRENCH_LCM_PYTHON_DIR})
  set(sources)
  set(python)
  foreach(input IN LISTS ARGN)
    get_filename_component(type ${input} NAME_WE)
    list(APPEND sources ${dir}/aerowrench_${type}.c ${dir}/aerowrench_${type}.h)
    list(APPEND python ${python_dir}/aerowrench/${type}.py)
  endforeach()
  add_custom_command(
    OUTPUT ${sources} ${python}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${dir} ${python_dir}
    COMMAND ${AEROWRENCH_LCM_GEN} --c --c-cpath ${dir} --c-hpath ${dir}
      --python --ppath ${python_dir} ${ARGN}
    DEPENDS ${ARGN}
    COMMENT "lcm-gen: ${target}"
    VERBATIM)
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${dir})
  target_link_libraries(${target} PUBLIC PkgConfig::AW_LCM)
  # lcm-gen's C code is not -Wextra clean (unused parameters); it is generated, not ours.
  target_compile_options(${target} PRIVATE -Wno-unused-parameter)
  add_custom_target(${target}_python ALL DEPENDS ${python})
  install(FILES ${ARGN} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerowrench/lcm)
  install(FILES ${python} DESTINATION ${CMAKE_INSTALL_DATADIR}/aerowrench/lcm/python/aerowrench)
endfunction()

aerowrench_add_lcm_types(aerowrench_lcmtypes ${CMAKE_CURRENT_SOURCE_DIR}/lcm/signals_t.lcm)

configure_file(src/aerowrench_version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/aerowrench_version.hpp
  @ONLY)

add_library(aerowrench_cosim STATIC
  src/temp_dir.cpp
  src/zip_archive.cpp
  src/model_description.cpp
  src/fmu_description.cpp
  src/fmu.cpp
  src/ssp_system.cpp
  src/output_path.cpp
  src/csv_writer.cpp
  src/lcm_log_file.cpp
  src/elf_check.cpp
  src/library_probe.cpp
  src/interrupt_signals.cpp
  src/progress_bar.cpp
  src/lcm_telemetry.cpp
  src/command_line.cpp
  src/master_options.cpp
  src/coupled_system.cpp
  src/stepping_scheme.cpp
  src/start_value.cpp
  src/cosim_master.cpp
  src/lcm_log_reader.cpp
  src/telemetry_plugin.cpp
  src/file_parameter.cpp
  src/array_range.cpp
  src/variable_list.cpp
  src/realtime_pacer.cpp
  src/single_fmu_system.cpp
  src/input_table.cpp
  src/table_inputs.cpp
  src/csv_metadata.cpp)
target_include_directories(aerowrench_cosim
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(aerowrench_cosim
  PUBLIC aerowrench_fmi2_headers aerowrench_lcmtypes aerowrench_cli
  PRIVATE PkgConfig::AW_LIBZIP PkgConfig::AW_PUGIXML ${CMAKE_DL_LIBS})

add_executable(aerowrench-cosim src/main.cpp)
target_link_libraries(aerowrench-cosim PRIVATE aerowrench_cosim)

add_executable(aerowrench-lcm2csv src/lcm2csv_main.cpp)
target_link_libraries(aerowrench-lcm2csv PRIVATE aerowrench_cosim)

install(TARGETS aerowrench-cosim aerowrench-lcm2csv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
