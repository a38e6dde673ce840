add_executable(design_model_tests
  design_io_test.cpp
  allocation_matrix_test.cpp
  reference_designs_test.cpp
)
target_link_libraries(design_model_tests PRIVATE aerowrench::design_model GTest::gtest_main)
target_compile_definitions(design_model_tests PRIVATE
  AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(design_model_tests DISCOVERY_TIMEOUT 60)

foreach(part wrench optimise)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
