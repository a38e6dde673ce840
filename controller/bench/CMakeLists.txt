# ns per call of each allocator and controller for n = 6, 7, 8 (not a test).
add_executable(aerowrench_controller_bench controller_bench.cpp)
target_link_libraries(aerowrench_controller_bench PRIVATE aerowrench::controller benchmark::benchmark)
# Reuses the test designs (reference files, the seeded n = 8 omniplus design).
target_include_directories(aerowrench_controller_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/controller
  ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(aerowrench_controller_bench PRIVATE AEROWRENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
