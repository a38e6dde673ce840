// The `design` String parameter shared by both FMUs: empty = resources/design.json, an
// absolute path as given, a relative path relative to resources/ (ARCHITECTURE.md, FMU contract).
#pragma once

#include <string>

#include "aerowrench/design/design.hpp"

namespace aerowrench::fmu {

std::string design_path(const std::string& parameter, const std::string& resource_dir);
// Reads and validates the design (read_design); throws DesignError naming the file and the
// reason, also for more than kMaxRotors rotors (the FMUs have 12 rotor channels).
Design load_design(const std::string& parameter, const std::string& resource_dir);
// "design '<path>' (<name>, <n> rotors)": how the adapters log the design they loaded.
std::string design_summary(const std::string& parameter, const std::string& resource_dir,
                           const Design& design);

}  // namespace aerowrench::fmu
