# The generic FMI tooling alone (tests/fmu/standalone): no design, controller, plant or
# fmu/drone in the tree; cli/ (the tools' command-line support) is, as the master needs it.
cmake_minimum_required(VERSION 3.20)
# The version of the project the tooling is part of (the top-level CMakeLists.txt).
project(aerowrench_fmi_tooling VERSION 0.1.0 LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_package(GTest REQUIRED)
enable_testing()
include(GoogleTest)
include(GNUInstallDirs)
foreach(folder cli fmu/fmi2 fmu/glue fmu/master tests/support tests/cli tests/fmu/fmi2
    tests/fmu/master)
  add_subdirectory(${folder})
endforeach()
