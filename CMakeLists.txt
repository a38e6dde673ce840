cmake_minimum_required(VERSION 3.20)
project(aerowrench VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AEROWRENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AEROWRENCH_BUILD_TESTS "Build the tests" ON)
option(AEROWRENCH_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
option(AEROWRENCH_BUILD_FUZZERS "Build the libFuzzer targets (clang only; scripts/fuzz)" OFF)

add_compile_options(-Wall -Wextra)
if(AEROWRENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
if(AEROWRENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
endif()
if(AEROWRENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# One target family per folder.
foreach(folder cli design controller plant fmu)
  add_subdirectory(${folder})
endforeach()
if(AEROWRENCH_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# Installed package: the design model and the controller library.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/aerowrenchConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/aerowrenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerowrench)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/aerowrenchConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(EXPORT aerowrenchTargets NAMESPACE aerowrench::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerowrench)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/aerowrenchConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/aerowrenchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/aerowrench)
