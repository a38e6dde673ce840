# FMI 2.0 conformance of the built FMUs through their real .so, loaded by the master's loader:
# the call-order matrix (under valgrind when it is there), the footnotes of fmi2SetXXX and
# fmi2Reset reruns.
add_executable(fmu_conformance_test built_fmu.cpp state_machine.cpp call_order_test.cpp
  settable_test.cpp reset_test.cpp)
target_link_libraries(fmu_conformance_test PRIVATE aerowrench_cosim GTest::gtest_main)
target_compile_definitions(fmu_conformance_test
  PRIVATE AEROWRENCH_FMU_DIR="${CMAKE_BINARY_DIR}/fmu")
add_dependencies(fmu_conformance_test DronePlant_fmu DroneController_fmu)
find_program(VALGRIND valgrind)
foreach(id DronePlant DroneController)
  set(command $<TARGET_FILE:fmu_conformance_test> --gtest_filter=*/${id})
  if(VALGRIND AND NOT AEROWRENCH_SANITIZE)
    set(command ${VALGRIND} --quiet --error-exitcode=3 --leak-check=full
      --errors-for-leak-kinds=definite,indirect
      --suppressions=${PROJECT_SOURCE_DIR}/tests/fmu/interface/valgrind.supp ${command})
  endif()
  add_test(NAME fmu_call_order_${id} COMMAND ${command})
endforeach()
add_test(NAME fmu_reset_rerun COMMAND fmu_conformance_test --gtest_filter=ResetRerun.*)
