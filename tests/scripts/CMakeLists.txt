# The sweep tests and the package's test run the master many times: each file is its own test
# (ctest -j runs them side by side).
set(sweep_tests sweep_bookkeeping sweep_signals sweep_dask sweep_classes threshold_plot package)
set(ignored)
foreach(name ${sweep_tests})
  list(APPEND ignored --ignore=${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  add_test(NAME scripts.${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.py)
  set_tests_properties(scripts.${name} PROPERTIES TIMEOUT 900
    ENVIRONMENT "AEROWRENCH_BUILD_DIR=${PROJECT_BINARY_DIR}")
endforeach()
add_test(NAME scripts.pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR} ${ignored})
set_tests_properties(scripts.pytest PROPERTIES TIMEOUT 300
  ENVIRONMENT "AEROWRENCH_BUILD_DIR=${PROJECT_BINARY_DIR}")
