# Tests of the bundled master (fmu/master) on a test-only FMU, AwTestLag (fmu/), packaged
# here at build time into AwTestLag.fmu and the system two_lags.ssp.

set(aw_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_library(AwTestLag MODULE fmu/aw_test_lag.c)
target_link_libraries(AwTestLag PRIVATE aerowrench_fmi2_headers m)
set_target_properties(AwTestLag PROPERTIES PREFIX "" OUTPUT_NAME AwTestLag C_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY ${aw_stage}/fmu/binaries/linux64)

set(aw_test_fmu ${aw_stage}/ssp/resources/AwTestLag.fmu)
set(aw_test_ssp ${CMAKE_CURRENT_BINARY_DIR}/two_lags.ssp)
set(aw_test_ssd ${aw_stage}/ssp/SystemStructure.ssd)
add_custom_command(
  OUTPUT ${aw_test_fmu}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/fmu/modelDescription.xml ${aw_stage}/fmu/
  COMMAND ${CMAKE_COMMAND} -E make_directory ${aw_stage}/ssp/resources
  COMMAND ${CMAKE_COMMAND} -E tar cf ${aw_test_fmu} --format=zip modelDescription.xml binaries
  WORKING_DIRECTORY ${aw_stage}/fmu
  DEPENDS AwTestLag ${CMAKE_CURRENT_SOURCE_DIR}/fmu/modelDescription.xml
  COMMENT "packaging AwTestLag.fmu"
  VERBATIM)
add_custom_command(
  OUTPUT ${aw_test_ssp} ${aw_test_ssd}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/two_lags.ssd ${aw_test_ssd}
  COMMAND ${CMAKE_COMMAND} -E tar cf ${aw_test_ssp} --format=zip SystemStructure.ssd resources
  WORKING_DIRECTORY ${aw_stage}/ssp
  DEPENDS ${aw_test_fmu} ${CMAKE_CURRENT_SOURCE_DIR}/two_lags.ssd
  COMMENT "packaging two_lags.ssp"
  VERBATIM)
add_library(AwLoaderCrash MODULE fmu/aw_loader_crash.c)
set_target_properties(AwLoaderCrash PROPERTIES PREFIX "")
add_library(AwLoaderExit MODULE fmu/aw_loader_exit.c)
set_target_properties(AwLoaderExit PROPERTIES PREFIX "")

add_custom_target(aw_master_test_packages ALL DEPENDS ${aw_test_ssp} ${aw_test_ssd})

add_executable(master_unit_tests
  model_description_test.cpp
  ssp_system_test.cpp
  fmu_test.cpp
  csv_writer_test.cpp
  lcm_telemetry_test.cpp
  master_options_test.cpp
  start_value_test.cpp
  coupled_system_test.cpp
  cosim_master_test.cpp
  zip_archive_test.cpp
  lcm_log_reader_test.cpp
  output_path_test.cpp
  elf_check_test.cpp
  lcm_log_file_test.cpp
  array_range_test.cpp
  realtime_pacer_test.cpp
  input_table_test.cpp
  csv_metadata_test.cpp)
target_link_libraries(master_unit_tests PRIVATE aerowrench_cosim aerowrench_test_support GTest::gtest_main)
target_compile_definitions(master_unit_tests PRIVATE
  AW_TEST_FMU="${aw_test_fmu}" AW_TEST_SSP="${aw_test_ssp}")
add_dependencies(master_unit_tests aw_master_test_packages)
gtest_discover_tests(master_unit_tests TEST_PREFIX "master." PROPERTIES TIMEOUT 60)

add_test(NAME master.cosim_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_cosim.py)
set_tests_properties(master.cosim_pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
  "AW_COSIM=$<TARGET_FILE:aerowrench-cosim>;AW_LCM2CSV=$<TARGET_FILE:aerowrench-lcm2csv>;AW_TEST_SSP=${aw_test_ssp};AW_TEST_SSD=${aw_test_ssd};AW_LOADER_CRASH=$<TARGET_FILE:AwLoaderCrash>;AW_LOADER_EXIT=$<TARGET_FILE:AwLoaderExit>")

# aerowrench-cosim on a single .fmu, and the CSVW metadata beside every CSV. Some cases run
# DronePlant.fmu, so the tooling's tree alone (tests/fmu/standalone) leaves them out.
if(EXISTS ${PROJECT_SOURCE_DIR}/fmu/plant_fmu)
  add_test(NAME master.single_fmu_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
      ${CMAKE_CURRENT_SOURCE_DIR}/test_single_fmu.py ${CMAKE_CURRENT_SOURCE_DIR}/test_csv_metadata.py)
  set_tests_properties(master.single_fmu_pytest PROPERTIES TIMEOUT 300 ENVIRONMENT
    "AW_COSIM=$<TARGET_FILE:aerowrench-cosim>;AW_LCM2CSV=$<TARGET_FILE:aerowrench-lcm2csv>;AW_TEST_SSP=${aw_test_ssp};AW_TEST_SSD=${aw_test_ssd};AW_TEST_FMU=${aw_test_fmu};AW_PLANT_FMU=${PROJECT_BINARY_DIR}/fmu/DronePlant.fmu;AW_LOADER_CRASH=$<TARGET_FILE:AwLoaderCrash>;AW_LOADER_EXIT=$<TARGET_FILE:AwLoaderExit>")
endif()
# One LCM release: headers, library and the build's lcm-gen (configure checks it too), and
# Python's lcm module (skipped, not failed, when PyPI has no wheel of the library's release).
add_test(NAME master.lcm_versions
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
    ${CMAKE_CURRENT_SOURCE_DIR}/test_lcm_versions.py)
set_tests_properties(master.lcm_versions PROPERTIES ENVIRONMENT "AW_LCM_GEN=${AEROWRENCH_LCM_GEN}")
add_test(NAME master.lcm_python_version
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lcm_python_version.py)
set_tests_properties(master.lcm_python_version PROPERTIES SKIP_RETURN_CODE 77)
