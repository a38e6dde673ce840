# The standalone controller library: allocators, wrench controllers, reference generators and the
# FlightController facade. Eigen and the design model only.
add_library(aerowrench_controller
  src/names.cpp
  src/allocation_data.cpp
  src/gain_checks.cpp
  src/pseudo_inverse_allocator.cpp
  src/null_space_shift_allocator.cpp
  src/min_norm_qp.cpp
  src/box_qp.cpp
  src/weighted_least_squares_allocator.cpp
  src/bounded_min_norm_allocator.cpp
  src/allocator_factory.cpp
  src/fault_tolerant_allocator.cpp
  src/so3.cpp
  src/model_feedforward.cpp
  src/quintic.cpp
  src/references.cpp
  src/pose_controller.cpp
  src/hybrid_controller.cpp
  src/controller_factory.cpp
  src/flight_controller.cpp
  src/hover_linearisation.cpp
  src/stability_margins.cpp
)
add_library(aerowrench::controller ALIAS aerowrench_controller)
set_target_properties(aerowrench_controller PROPERTIES EXPORT_NAME controller OUTPUT_NAME aerowrench_controller)
target_include_directories(aerowrench_controller PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(aerowrench_controller PUBLIC aerowrench::design_model Eigen3::Eigen)

install(TARGETS aerowrench_controller EXPORT aerowrenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/aerowrench/controller DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aerowrench)

add_subdirectory(margins)

if(AEROWRENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
