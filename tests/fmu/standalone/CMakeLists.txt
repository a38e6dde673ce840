# The generic FMI tooling (fmu/fmi2, fmu/glue, fmu/master) builds and passes its tests without
# the rest of the repository: check_standalone.cmake copies only those folders, the command-line
# support they use (cli), their tests (tests/fmu/fmi2, tests/fmu/master, tests/cli) and
# tests/support into a scratch tree with project/CMakeLists.txt on top, and configures, builds
# and runs the tests there.
add_test(NAME fmu_generic_tooling_standalone
  COMMAND ${CMAKE_COMMAND}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DPROJECT_FILE=${CMAKE_CURRENT_SOURCE_DIR}/project/CMakeLists.txt
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_standalone.cmake)
set_tests_properties(fmu_generic_tooling_standalone PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
