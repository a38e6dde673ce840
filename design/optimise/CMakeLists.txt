# The design optimisers (Park & Kim, Tognon & Franchi) and the aerowrench-design tool.
# Ipopt and Clp are used here only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_package(Threads REQUIRED)  # the progress line's watcher (restart_watcher.hpp)

add_library(aerowrench_optimise
  rotor_geometry.cpp
  clp_lp.cpp
  verification.cpp
  ipopt_runner.cpp
  started_nlp.cpp
  park_kim_nlp.cpp
  restart_table.cpp
  progress_line.cpp
  restart_watcher.cpp
  parallel_restarts.cpp
  forked_workers.cpp
  park_kim.cpp
  tognon_nlp.cpp
  tognon_eigen_nlp.cpp
  failure_null_margin.cpp
  fault_tolerant_nlp.cpp
  tognon.cpp
  rotor_failures.cpp
  analysis.cpp
  config.cpp
)
add_library(aerowrench::optimise ALIAS aerowrench_optimise)
target_include_directories(aerowrench_optimise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerowrench_optimise
  PUBLIC aerowrench::wrench_sets aerowrench::design_model PkgConfig::IPOPT nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::CLP Threads::Threads)

add_executable(aerowrench-design aerowrench_design_main.cpp tool_help.cpp)
target_link_libraries(aerowrench-design PRIVATE aerowrench::optimise aerowrench_cli)
target_compile_definitions(aerowrench-design PRIVATE AEROWRENCH_VERSION="${PROJECT_VERSION}")
install(TARGETS aerowrench-design RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
