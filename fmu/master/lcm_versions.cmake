# One LCM release for the headers, the library and lcm-gen: lcm-gen's C code is built against the
# headers and linked with the library, and PyPI's lcm wheel puts an lcm-gen of its own on PATH.

# aerowrench_lcm_header_version(<var> <include dir>): "X.Y.Z" of the headers in <include dir>, from
# lcm/lcm_version.h (LCM_VERSION_MAJOR/MINOR/PATCH, LCM >= 1.4) or else lcm/lcm.h
# (LCM_MAJOR/MINOR/MICRO_VERSION); "unknown" when neither says.
function(aerowrench_lcm_header_version var include_dir)
  set(version unknown)
  foreach(pair "lcm_version.h;VERSION_MAJOR;VERSION_MINOR;VERSION_PATCH"
               "lcm.h;MAJOR_VERSION;MINOR_VERSION;MICRO_VERSION")
    list(POP_FRONT pair header)
    if(version STREQUAL unknown AND EXISTS ${include_dir}/lcm/${header})
      file(READ ${include_dir}/lcm/${header} text)
      set(parts)
      foreach(name IN LISTS pair)
        if(text MATCHES "#define[ \t]+LCM_${name}[ \t]+([0-9]+)")
          list(APPEND parts ${CMAKE_MATCH_1})
        endif()
      endforeach()
      list(LENGTH parts count)
      if(count EQUAL 3)
        list(JOIN parts . version)
      endif()
    endif()
  endforeach()
  set(${var} ${version} PARENT_SCOPE)
endfunction()

# aerowrench_check_lcm_versions(<include dir> <library version> <lcm-gen>): a fatal error naming
# the three versions unless they are one.
function(aerowrench_check_lcm_versions include_dir library_version lcm_gen)
  aerowrench_lcm_header_version(header ${include_dir})
  execute_process(COMMAND ${lcm_gen} --version OUTPUT_VARIABLE out ERROR_VARIABLE out
    RESULT_VARIABLE result)
  set(generator unknown)
  if(result EQUAL 0 AND out MATCHES "([0-9]+\\.[0-9]+\\.[0-9]+)")
    set(generator ${CMAKE_MATCH_1})
  endif()
  if(NOT header STREQUAL library_version OR NOT generator STREQUAL library_version)
    message(FATAL_ERROR "LCM versions differ: headers ${header} (${include_dir}/lcm), library "
      "${library_version} (pkg-config lcm --modversion), lcm-gen ${generator} (${lcm_gen}). "
      "Use one LCM install: -DAEROWRENCH_LCM_GEN=<its lcm-gen> and PKG_CONFIG_PATH to its lcm.pc.")
  endif()
  message(STATUS "LCM ${library_version}: headers, library and lcm-gen (${lcm_gen}) agree")
endfunction()
