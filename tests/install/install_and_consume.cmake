# cmake -P script: install; check that the data the installed tools need is there (the designs,
# FMUs, systems and LCM types of the source tree, under share/aerowrench/); configure the
# consumer with find_package(aerowrench), build and run it on an installed design; run the
# installed aerowrench-cosim on an installed system for a short stop time.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(share ${prefix}/share/aerowrench)
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    WORKING_DIRECTORY ${WORK_DIR})
  message(STATUS "${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component Unspecified)

set(expected fmus/DronePlant.fmu fmus/DroneController.fmu)
file(GLOB designs RELATIVE ${SOURCE_DIR}/design ${SOURCE_DIR}/design/designs/*.json)
file(GLOB ssds ${SOURCE_DIR}/fmu/systems/*.ssd)
file(GLOB lcm_types ${SOURCE_DIR}/fmu/master/lcm/*.lcm ${SOURCE_DIR}/fmu/drone/lcm/*.lcm)
list(APPEND expected ${designs})
foreach(ssd IN LISTS ssds)
  get_filename_component(name ${ssd} NAME_WE)
  list(APPEND expected systems/${name}.ssp)
endforeach()
foreach(type IN LISTS lcm_types)
  get_filename_component(name ${type} NAME)
  get_filename_component(stem ${type} NAME_WE)
  list(APPEND expected lcm/${name} lcm/python/aerowrench/${stem}.py)
endforeach()
foreach(file IN LISTS expected)
  if(NOT EXISTS ${share}/${file})
    message(FATAL_ERROR "not installed: share/aerowrench/${file}")
  endif()
endforeach()
list(LENGTH expected count)
message(STATUS "${count} data files installed under ${share}")

# The installed Python types on their own (-S: without the virtual environment's aerowrench):
# a message encoded and decoded by the installed module.
set(roundtrip "import aerowrench.signals_t as m, aerowrench.drone_state_t\n\
assert m.__file__.startswith('${share}/lcm/python/'), m.__file__\n\
s = m.signals_t(); s.component = 'plant'; s.num_signals = 1; s.name = ['x']; s.value = [2.5]\n\
b = m.signals_t.decode(s.encode())\n\
assert (b.component, list(b.name), list(b.value)) == ('plant', ['x'], [2.5])")
run(${CMAKE_COMMAND} -E env PYTHONPATH=${share}/lcm/python ${PYTHON} -S -c "${roundtrip}")

run(${CMAKE_COMMAND} -S ${CONSUMER_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release)
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# Park & Kim's Table I design (n = 6: the allocation is unique) against the paper's u_h.
run(${WORK_DIR}/build/consumer ${share}/designs/park_kim_table1.json)
if(NOT output STREQUAL "hover thrust [N]: 9.31 5.33 7.92 9.31 5.33 7.92\n")
  message(FATAL_ERROR "the consumer's hover thrust is not Table I's u_h: ${output}")
endif()

# 0.05 s of the Tognon tracking system at its 1 ms step: a header and 51 rows, the last at 0.05 s.
set(csv ${WORK_DIR}/tf_tracking.csv)
run(${prefix}/bin/aerowrench-cosim ${share}/systems/tf_tracking.ssp --stop 0.05 -o ${csv})
file(STRINGS ${csv} rows)
list(LENGTH rows row_count)
list(GET rows -1 last)
string(REGEX MATCH "^[^,]*" last_time "${last}")
if(NOT row_count EQUAL 52 OR last_time LESS 0.0499999 OR last_time GREATER 0.0500001)
  message(FATAL_ERROR "${csv}: ${row_count} lines, the last at t = '${last_time}'")
endif()
