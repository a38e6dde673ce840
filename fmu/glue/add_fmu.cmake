# aerowrench_add_fmu(<modelIdentifier> XML <modelDescription.xml> SOURCES <adapter sources>
#                    LIBRARIES <libraries> [RESOURCES <path in resources/>=<file> ...]
#                    [DOCUMENTATION_NOTES <HTML fragment>] [INITIAL_OUTPUTS_READ_INPUTS])
# Builds binaries/linux64/<id>.so (only fmi2* exported, DT_RPATH $ORIGIN), generates the
# value-reference header <id>_variables.hpp and the packed modelDescription.xml (with its
# <ModelStructure> and generationDateAndTime) from the XML source, and packs ${CMAKE_BINARY_DIR}/fmu/<id>.fmu with the
# RESOURCES and documentation/index.html (the variables, after DOCUMENTATION_NOTES).
# INITIAL_OUTPUTS_READ_INPUTS: the adapter computes its first outputs from its inputs (the
# outputs' initial dependencies list the inputs; generate_model_description.py).
find_program(AEROWRENCH_PATCHELF patchelf REQUIRED)

function(aerowrench_add_fmu id)
  cmake_parse_arguments(ARG "INITIAL_OUTPUTS_READ_INPUTS" "XML;DOCUMENTATION_NOTES"
    "SOURCES;LIBRARIES;RESOURCES" ${ARGN})
  set(glue ${CMAKE_CURRENT_FUNCTION_LIST_DIR})
  set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(header ${gen_dir}/${id}_variables.hpp)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${Python3_EXECUTABLE} ${glue}/generate_variables.py ${ARG_XML} ${header}
    DEPENDS ${ARG_XML} ${glue}/generate_variables.py
    COMMENT "Generating ${id} value references from ${ARG_XML}" VERBATIM)
  # generationDateAndTime: SOURCE_DATE_EPOCH when set, else the time of the sources' last commit
  # (reproducible builds); left out for sources outside git.
  if(DEFINED ENV{SOURCE_DATE_EPOCH})
    set(generated_at $ENV{SOURCE_DATE_EPOCH})
  else()
    execute_process(COMMAND git -C ${CMAKE_SOURCE_DIR} log -1 --format=%ct
      OUTPUT_VARIABLE generated_at OUTPUT_STRIP_TRAILING_WHITESPACE
      RESULT_VARIABLE git_status ERROR_QUIET)
    if(NOT git_status EQUAL 0)
      set(generated_at "")
    endif()
  endif()
  set(packed_xml ${gen_dir}/modelDescription.xml)
  set(initial_dependencies)
  if(ARG_INITIAL_OUTPUTS_READ_INPUTS)
    set(initial_dependencies --initial-outputs-read-inputs)
  endif()
  add_custom_command(OUTPUT ${packed_xml}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${Python3_EXECUTABLE} ${glue}/generate_model_description.py ${ARG_XML} ${packed_xml}
      ${generated_at} ${initial_dependencies}
    DEPENDS ${ARG_XML} ${glue}/generate_model_description.py ${glue}/generate_variables.py
    COMMENT "Generating ${id}'s packed modelDescription.xml" VERBATIM)

  set(stage ${CMAKE_BINARY_DIR}/fmu/${id})
  add_library(${id} SHARED ${ARG_SOURCES} ${header})
  target_include_directories(${id} PRIVATE ${gen_dir})
  target_link_libraries(${id} PRIVATE aerowrench::fmu_glue ${ARG_LIBRARIES})
  set(version_script ${glue}/fmi2_exports.map)
  target_link_options(${id} PRIVATE -Wl,--version-script=${version_script} -Wl,--no-undefined
    -Wl,--disable-new-dtags)
  set_target_properties(${id} PROPERTIES
    PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "\$ORIGIN"
    LINK_DEPENDS ${version_script})

  set(fmu ${CMAKE_BINARY_DIR}/fmu/${id}.fmu)
  set(resource_files)
  foreach(entry IN LISTS ARG_RESOURCES)
    string(REGEX REPLACE "^[^=]*=" "" file ${entry})
    list(APPEND resource_files ${file})
  endforeach()
  string(REPLACE ";" "|" resources "${ARG_RESOURCES}")
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -DSTAGE=${stage} -DFMU=${fmu} -DXML=${packed_xml}
      -DLIBRARY=$<TARGET_FILE:${id}> -DRESOURCES=${resources}
      -DDOCUMENTATION_NOTES=${ARG_DOCUMENTATION_NOTES} -DPATCHELF=${AEROWRENCH_PATCHELF}
      -DPYTHON=${Python3_EXECUTABLE} -DGLUE_DIR=${glue}
      -P ${glue}/package_fmu.cmake
    DEPENDS ${id} ${packed_xml} ${resource_files} ${ARG_DOCUMENTATION_NOTES}
      ${glue}/package_fmu.cmake ${glue}/generate_documentation.py ${glue}/write_zip.py
    COMMENT "Packing ${fmu}" VERBATIM)
  add_custom_target(${id}_fmu ALL DEPENDS ${fmu})
endfunction()
