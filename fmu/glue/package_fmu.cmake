# Packs one FMU (run by aerowrench_add_fmu with cmake -P). Inputs: STAGE, FMU, XML (the packed
# modelDescription.xml), LIBRARY, RESOURCES ('|'-separated <path in resources/>=<file>),
# DOCUMENTATION_NOTES (an HTML fragment, may be empty), PATCHELF, PYTHON, GLUE_DIR.
# Every library the .so needs that is not part of the base system is copied next to it and
# given DT_RPATH $ORIGIN, so that the loader finds it and its own dependencies there.
set(base_libraries libc.so.6 libm.so.6 libstdc++.so.6 libgcc_s.so.1 libdl.so.2
  libpthread.so.0 librt.so.1 ld-linux-x86-64.so.2 linux-vdso.so.1)

string(REPLACE "|" ";" RESOURCES "${RESOURCES}")
get_filename_component(lib_dir ${LIBRARY} DIRECTORY)
get_filename_component(lib_name ${LIBRARY} NAME)
file(GLOB stale ${lib_dir}/*)
list(REMOVE_ITEM stale ${LIBRARY})
if(stale)
  file(REMOVE ${stale})
endif()
file(REMOVE_RECURSE ${STAGE}/resources ${STAGE}/documentation ${STAGE}/modelDescription.xml)

execute_process(COMMAND ldd ${LIBRARY} OUTPUT_VARIABLE ldd_out RESULT_VARIABLE ldd_rc)
if(NOT ldd_rc EQUAL 0)
  message(FATAL_ERROR "ldd ${LIBRARY} failed")
endif()
string(REPLACE "\n" ";" ldd_lines "${ldd_out}")
foreach(line IN LISTS ldd_lines)
  if(line MATCHES "^[ \t]*([^ \t]+) => not found")
    message(FATAL_ERROR "${lib_name} needs ${CMAKE_MATCH_1}, which is not found")
  endif()
  if(line MATCHES "^[ \t]*([^ \t]+) => ([^ \t]+) \\(")
    set(needed ${CMAKE_MATCH_1})
    set(path ${CMAKE_MATCH_2})
    list(FIND base_libraries ${needed} base)
    if(base EQUAL -1)
      file(COPY_FILE ${path} ${lib_dir}/${needed})
      execute_process(COMMAND ${PATCHELF} --force-rpath --set-rpath "$ORIGIN" ${lib_dir}/${needed}
        RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0)
        message(FATAL_ERROR "patchelf failed on ${lib_dir}/${needed}")
      endif()
    endif()
  endif()
endforeach()

file(COPY_FILE ${XML} ${STAGE}/modelDescription.xml)

file(MAKE_DIRECTORY ${STAGE}/resources)
foreach(entry IN LISTS RESOURCES)
  string(REGEX MATCH "^([^=]+)=(.+)$" matched ${entry})
  if(NOT matched)
    message(FATAL_ERROR "resource '${entry}' is not <path in resources/>=<file>")
  endif()
  get_filename_component(folder ${STAGE}/resources/${CMAKE_MATCH_1} DIRECTORY)
  file(MAKE_DIRECTORY ${folder})
  file(COPY_FILE ${CMAKE_MATCH_2} ${STAGE}/resources/${CMAKE_MATCH_1})
endforeach()

file(MAKE_DIRECTORY ${STAGE}/documentation)
execute_process(COMMAND ${PYTHON} ${GLUE_DIR}/generate_documentation.py ${XML}
  ${STAGE}/documentation/index.html ${DOCUMENTATION_NOTES} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate_documentation.py failed")
endif()

file(REMOVE ${FMU})
# The shared libraries are stored uncompressed: a master unzips the FMU at every start.
execute_process(COMMAND ${PYTHON} ${GLUE_DIR}/write_zip.py ${FMU} ${STAGE} --store binaries/
  modelDescription.xml binaries resources documentation RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "zipping ${FMU} failed")
endif()
