# Installs the package into a scratch prefix, checks its data files and Python LCM types, builds
# an outside project against it and runs the installed co-simulation master on an installed system.
add_test(NAME install_and_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DPYTHON=${Python3_EXECUTABLE}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install_and_find_package PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)

# README.md's consumer is tests/install/consumer, quoted verbatim.
add_test(NAME install_readme_quotes_the_consumer
  COMMAND ${CMAKE_COMMAND}
    -DREADME=${PROJECT_SOURCE_DIR}/README.md
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_quotes_consumer.cmake)
