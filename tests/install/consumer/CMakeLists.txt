# An outside project: only find_package(aerowrench) and the imported targets.
cmake_minimum_required(VERSION 3.20)
project(aerowrench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(aerowrench 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE aerowrench::controller)
