# Command-line support shared by the tools (aerowrench-cosim, aerowrench-design): did-you-mean
# suggestions for the options and commands of a CLI11 parser.
find_package(CLI11 2 CONFIG REQUIRED)
add_library(aerowrench_cli STATIC src/did_you_mean.cpp)
target_include_directories(aerowrench_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(aerowrench_cli PUBLIC CLI11::CLI11)
