# Run by the fmu_generic_tooling_standalone test (CMakeLists.txt beside this file). Inputs:
# SOURCE_DIR, PROJECT_FILE, WORK_DIR, GENERATOR.
set(tree ${WORK_DIR}/tree)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${tree})
file(REMOVE ${build}/CMakeCache.txt)  # configured afresh each time; the objects are reused
foreach(folder cli fmu/fmi2 fmu/glue fmu/master tests/support tests/cli tests/fmu/fmi2
    tests/fmu/master)
  get_filename_component(parent ${tree}/${folder} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(COPY ${SOURCE_DIR}/${folder} DESTINATION ${parent})
endforeach()
file(COPY_FILE ${PROJECT_FILE} ${tree}/CMakeLists.txt)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} of the generic FMI tooling alone failed:\n${out}")
  endif()
endfunction()
run(configure ${CMAKE_COMMAND} -S ${tree} -B ${build} -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release)
run(build ${CMAKE_COMMAND} --build ${build})
run(tests ${CMAKE_CTEST_COMMAND} --test-dir ${build} --output-on-failure)
