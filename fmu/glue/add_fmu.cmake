# aerowrench_add_fmu(<modelIdentifier> XML <modelDescription.xml> SOURCES <adapter sources>
#                    LIBRARIES <libraries> DESIGNS <design json files> DEFAULT_DESIGNS <candidates>)
# Builds binaries/linux64/<id>.so (only fmi2* exported, DT_RPATH $ORIGIN), generates the
# value-reference header <id>_variables.hpp from the XML, and packs ${CMAKE_BINARY_DIR}/fmu/<id>.fmu.
# DEFAULT_DESIGNS: the first existing file becomes resources/design.json.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(AEROWRENCH_PYTHON ${Python3_EXECUTABLE} CACHE INTERNAL "Python used by the FMU build")
find_program(AEROWRENCH_PATCHELF patchelf REQUIRED)
set(AEROWRENCH_FMU_GLUE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "fmu/glue source directory")

function(aerowrench_add_fmu id)
  cmake_parse_arguments(ARG "" "XML" "SOURCES;LIBRARIES;DESIGNS;DEFAULT_DESIGNS" ${ARGN})
  set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(header ${gen_dir}/${id}_variables.hpp)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}
    COMMAND ${AEROWRENCH_PYTHON} ${AEROWRENCH_FMU_GLUE_DIR}/generate_variables.py ${ARG_XML} ${header}
    DEPENDS ${ARG_XML} ${AEROWRENCH_FMU_GLUE_DIR}/generate_variables.py
    COMMENT "Generating ${id} value references from ${ARG_XML}" VERBATIM)

  set(stage ${CMAKE_BINARY_DIR}/fmu/${id})
  add_library(${id} SHARED ${ARG_SOURCES} ${header})
  target_include_directories(${id} PRIVATE ${gen_dir})
  target_link_libraries(${id} PRIVATE aerowrench::fmu_glue ${ARG_LIBRARIES})
  set(version_script ${AEROWRENCH_FMU_GLUE_DIR}/fmi2_exports.map)
  target_link_options(${id} PRIVATE -Wl,--version-script=${version_script} -Wl,--no-undefined
    -Wl,--disable-new-dtags)
  set_target_properties(${id} PROPERTIES
    PREFIX "" OUTPUT_NAME ${id}
    LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/linux64
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "\$ORIGIN"
    LINK_DEPENDS ${version_script})

  set(fmu ${CMAKE_BINARY_DIR}/fmu/${id}.fmu)
  string(REPLACE ";" "|" designs "${ARG_DESIGNS}")
  string(REPLACE ";" "|" defaults "${ARG_DEFAULT_DESIGNS}")
  set(doc ${stage}/documentation/index.html)
  add_custom_command(OUTPUT ${fmu}
    COMMAND ${CMAKE_COMMAND} -DSTAGE=${stage} -DFMU=${fmu} -DXML=${ARG_XML}
      -DLIBRARY=$<TARGET_FILE:${id}> -DDESIGNS=${designs}
      -DDEFAULT_DESIGNS=${defaults} -DPATCHELF=${AEROWRENCH_PATCHELF}
      -DPYTHON=${AEROWRENCH_PYTHON} -DGLUE_DIR=${AEROWRENCH_FMU_GLUE_DIR}
      -P ${AEROWRENCH_FMU_GLUE_DIR}/package_fmu.cmake
    DEPENDS ${id} ${ARG_XML} ${ARG_DESIGNS} ${AEROWRENCH_FMU_GLUE_DIR}/package_fmu.cmake
      ${AEROWRENCH_FMU_GLUE_DIR}/generate_documentation.py ${AEROWRENCH_FMU_GLUE_DIR}/write_zip.py
    COMMENT "Packing ${fmu}" VERBATIM)
  add_custom_target(${id}_fmu ALL DEPENDS ${fmu})
endfunction()
