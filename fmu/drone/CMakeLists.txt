# The drone parts of fmu/: what the generic glue and master must not know. Linked only by the
# two FMU adapters (design parameter, packaging), the master's executable (drone telemetry,
# the --design option) and the benchmark host.

# The `design` parameter of both FMUs (path resolution against resources/, loading, checks).
add_library(aerowrench_fmu_design STATIC src/design_parameter.cpp)
add_library(aerowrench::fmu_design ALIAS aerowrench_fmu_design)
target_include_directories(aerowrench_fmu_design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerowrench_fmu_design PUBLIC aerowrench::design_model)
set_target_properties(aerowrench_fmu_design PROPERTIES
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# aerowrench_add_drone_fmu(<id> XML <xml> SOURCES <sources> LIBRARIES <libraries>
#                          [INITIAL_OUTPUTS_READ_INPUTS]): a drone FMU (aerowrench_add_fmu) with
# every reference design packed for its design parameter: resources/designs/*.json, and the
# optimised Park & Kim design as resources/design.json; installed in share/aerowrench/fmus/.
function(aerowrench_add_drone_fmu id)
  cmake_parse_arguments(ARG "INITIAL_OUTPUTS_READ_INPUTS" "XML" "SOURCES;LIBRARIES" ${ARGN})
  set(initial_dependencies)
  if(ARG_INITIAL_OUTPUTS_READ_INPUTS)
    set(initial_dependencies INITIAL_OUTPUTS_READ_INPUTS)
  endif()
  set(default_design ${PROJECT_SOURCE_DIR}/design/designs/park_kim_optimised.json)
  file(GLOB designs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/design/designs/*.json)
  set(resources design.json=${default_design})
  foreach(design IN LISTS designs)
    get_filename_component(name ${design} NAME)
    list(APPEND resources designs/${name}=${design})
  endforeach()
  get_filename_component(default_name ${default_design} NAME)
  set(notes ${CMAKE_CURRENT_BINARY_DIR}/${id}_documentation_notes.html)
  configure_file(${CMAKE_CURRENT_FUNCTION_LIST_DIR}/documentation_notes.html.in ${notes} @ONLY)
  aerowrench_add_fmu(${id} XML ${ARG_XML} SOURCES ${ARG_SOURCES}
    LIBRARIES ${ARG_LIBRARIES}
    RESOURCES ${resources} DOCUMENTATION_NOTES ${notes} ${initial_dependencies})
  install(FILES ${CMAKE_BINARY_DIR}/fmu/${id}.fmu DESTINATION ${CMAKE_INSTALL_DATADIR}/aerowrench/fmus)
endfunction()

# Drone telemetry: aerowrench.drone_state_t (lcm/drone_state_t.lcm) assembled from the plant's
# and the controller's variables.
aerowrench_add_lcm_types(aerowrench_drone_lcmtypes ${CMAKE_CURRENT_SOURCE_DIR}/lcm/drone_state_t.lcm)
add_library(aerowrench_drone_telemetry STATIC src/drone_state_telemetry.cpp)
target_include_directories(aerowrench_drone_telemetry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerowrench_drone_telemetry
  PUBLIC aerowrench_drone_lcmtypes aerowrench::design_model)

# The --lcm-drone option, plugged into the master's executable: an object library, so that its
# registration is linked although nothing references it.
add_library(aerowrench_drone_state_plugin OBJECT src/drone_state_plugin.cpp)
target_link_libraries(aerowrench_drone_state_plugin PUBLIC aerowrench_drone_telemetry aerowrench_cosim)
target_link_libraries(aerowrench-cosim PRIVATE aerowrench_drone_state_plugin)

# The --design option, plugged into the master's executable the same way.
add_library(aerowrench_design_option OBJECT src/design_option.cpp)
target_link_libraries(aerowrench_design_option PUBLIC aerowrench_cosim)
target_link_libraries(aerowrench-cosim PRIVATE aerowrench_design_option)
