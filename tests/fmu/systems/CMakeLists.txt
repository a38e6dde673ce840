find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME systems.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(systems.pytest PROPERTIES TIMEOUT 900
  ENVIRONMENT "AEROWRENCH_BUILD_DIR=${PROJECT_BINARY_DIR};AEROWRENCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
