# Stress of the built FMUs through their real .so, under valgrind when it is there.
add_executable(fmu_stress_test fmu_stress_test.cpp)
target_link_libraries(fmu_stress_test PRIVATE aerowrench_cosim)
find_program(VALGRIND valgrind)
foreach(id DronePlant DroneController)
  set(fmu ${CMAKE_BINARY_DIR}/fmu/${id}.fmu)
  if(VALGRIND AND NOT AEROWRENCH_SANITIZE)
    add_test(NAME fmu_stress_${id}
      COMMAND ${VALGRIND} --error-exitcode=3 --leak-check=full --errors-for-leak-kinds=definite,indirect
              --suppressions=${PROJECT_SOURCE_DIR}/tests/fmu/interface/valgrind.supp
              $<TARGET_FILE:fmu_stress_test> ${fmu} 1000 20 50)
  else()
    add_test(NAME fmu_stress_${id} COMMAND $<TARGET_FILE:fmu_stress_test> ${fmu} 1000 20 50)
  endif()
  set_tests_properties(fmu_stress_${id} PROPERTIES TIMEOUT 900)
endforeach()
