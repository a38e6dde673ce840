# The design model: Eigen + JSON only (no Ipopt). Used by controller/, plant/ and fmu/.
add_library(aerowrench_design_model
  src/design_io.cpp
  src/design_fingerprint.cpp
  src/design_validation.cpp
  src/allocation_matrix.cpp
  src/positive_null_vector.cpp
  src/rotor_subset.cpp
  src/output_file.cpp
)
add_library(aerowrench::design_model ALIAS aerowrench_design_model)
set_target_properties(aerowrench_design_model PROPERTIES EXPORT_NAME design_model OUTPUT_NAME aerowrench_design_model)
target_include_directories(aerowrench_design_model PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aerowrench_design_model PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)

install(TARGETS aerowrench_design_model EXPORT aerowrenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/aerowrench/design DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerowrench)
install(DIRECTORY designs DESTINATION ${CMAKE_INSTALL_DATADIR}/aerowrench)

# Wrench sets (hyperplane shifting, required sets, margins, efficiencies): Eigen only.
add_subdirectory(wrench)

# The optimisers and the command-line tool (Ipopt, Clp) live in optimise/.
add_subdirectory(optimise)
