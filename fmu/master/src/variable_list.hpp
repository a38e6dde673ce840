// aerowrench-cosim --list: the variables of every component of a system, as a table.
#pragma once

#include <filesystem>
#include <string>

namespace aerowrench::cosim {

// One header line, then one line per variable of every component in SSD order (FMU
// variable order): component.name, causality, type, unit, start, description, in columns
// aligned with spaces ("-" for no unit or start). Reads each FMU's modelDescription.xml
// without loading its binary; throws like load_system() and the model description reader.
std::string variable_listing(const std::filesystem::path& system_file);

}  // namespace aerowrench::cosim
