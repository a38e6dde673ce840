# aerowrench-margins: the stability margins of a design and a gain set at hover (JSON or CSV).
# Reads controller gains from SSP parameter sets (.ssv) with pugixml.
find_package(PkgConfig REQUIRED)
pkg_check_modules(AW_MARGINS_PUGIXML REQUIRED IMPORTED_TARGET pugixml)
add_executable(aerowrench-margins aerowrench_margins_main.cpp controller_parameters.cpp)
target_link_libraries(aerowrench-margins PRIVATE aerowrench::controller nlohmann_json::nlohmann_json
  PkgConfig::AW_MARGINS_PUGIXML)
install(TARGETS aerowrench-margins RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
