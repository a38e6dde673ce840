# Wrench sets of a design (Park & Kim eqs. 8-24): Eigen and the design model only.
add_library(aerowrench_wrench_sets
  hyperplane_shifting.cpp
  required_wrench.cpp
  box_lp.cpp
  force_capability.cpp
)
add_library(aerowrench::wrench_sets ALIAS aerowrench_wrench_sets)
set_target_properties(aerowrench_wrench_sets PROPERTIES EXPORT_NAME wrench_sets OUTPUT_NAME aerowrench_wrench_sets)
target_link_libraries(aerowrench_wrench_sets PUBLIC aerowrench::design_model Eigen3::Eigen)

install(TARGETS aerowrench_wrench_sets EXPORT aerowrenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
