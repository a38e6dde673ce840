# FMU interface tests: the glue with a fake model (GoogleTest), the
# drone bindings, instantiate/free cycles of the built FMUs under valgrind, and the pytest
# suite on the packed .fmu files (FMPy).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/FakeModel_variables.hpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fmu/glue/generate_variables.py
    ${CMAKE_CURRENT_SOURCE_DIR}/FakeModel.xml ${CMAKE_CURRENT_BINARY_DIR}/generated/FakeModel_variables.hpp
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/FakeModel.xml ${PROJECT_SOURCE_DIR}/fmu/glue/generate_variables.py
  VERBATIM)
add_executable(fmu_glue_test glue_test.cpp fake_model.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/FakeModel_variables.hpp)
target_include_directories(fmu_glue_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(fmu_glue_test PRIVATE aerowrench::fmu_glue GTest::gtest_main)
gtest_discover_tests(fmu_glue_test TEST_PREFIX "fmu_glue.")

# The two FMUs' binding tables against their model descriptions and libraries.
add_executable(fmu_binding_test binding_test.cpp)
target_link_libraries(fmu_binding_test PRIVATE aerowrench_drone_plant_model
  aerowrench_drone_controller_model GTest::gtest_main)
target_compile_definitions(fmu_binding_test PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(fmu_binding_test TEST_PREFIX "fmu_binding.")

add_executable(fmu_lifecycle_test fmu_lifecycle_test.cpp)
target_link_libraries(fmu_lifecycle_test PRIVATE aerowrench_fmi2_headers ${CMAKE_DL_LIBS})
find_program(AEROWRENCH_VALGRIND valgrind)
foreach(id DronePlant DroneController)
  set(command $<TARGET_FILE:fmu_lifecycle_test> ${CMAKE_BINARY_DIR}/fmu/${id} ${id} 1000 20)
  if(AEROWRENCH_VALGRIND AND NOT AEROWRENCH_SANITIZE)
    set(command ${AEROWRENCH_VALGRIND} --quiet --leak-check=full --error-exitcode=1
      --suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp
      --errors-for-leak-kinds=definite,indirect ${command})
  endif()
  add_test(NAME fmu_lifecycle_${id} COMMAND ${command})
endforeach()

# In a sanitizer build scripts/test-sanitize runs it with libasan preloaded into Python.
add_test(NAME fmu_interface_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(fmu_interface_pytest PROPERTIES
  ENVIRONMENT AEROWRENCH_BUILD_DIR=${CMAKE_BINARY_DIR} TIMEOUT 600)
