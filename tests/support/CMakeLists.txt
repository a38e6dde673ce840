# Test support shared by the folders' tests. aerowrench_test_support: header-only helpers
# (error_text.hpp). aerowrench_allocation_counter compiles the operator new counter into each
# test executable that links it.
add_library(aerowrench_test_support INTERFACE)
target_include_directories(aerowrench_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
add_library(aerowrench_allocation_counter INTERFACE)
target_sources(aerowrench_allocation_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/allocation_counter.cpp)
target_include_directories(aerowrench_allocation_counter INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# aerowrench_test_designs: the repository's paths and reference designs (reference_designs.hpp).
add_library(aerowrench_test_designs INTERFACE)
target_include_directories(aerowrench_test_designs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(aerowrench_test_designs INTERFACE
  AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(aerowrench_test_designs INTERFACE aerowrench::design_model)
