add_test(NAME scripts.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(scripts.pytest PROPERTIES TIMEOUT 300
  ENVIRONMENT "AEROWRENCH_BUILD_DIR=${PROJECT_BINARY_DIR}")
