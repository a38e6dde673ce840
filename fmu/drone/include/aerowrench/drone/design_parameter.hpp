// The `design` String parameter shared by both FMUs: empty = resources/design.json, an
// absolute path as given, a relative path relative to resources/ (ARCHITECTURE.md, FMU contract).
#pragma once

#include <optional>
#include <string>

#include "aerowrench/design/design.hpp"

namespace aerowrench::fmu {

std::string design_path(const std::string& parameter, const std::string& resource_dir);
// The design parameter the adapters load: the `design` path when it is not empty, else the
// packaged design the `packaged_design` Enumeration names (designs/<name>.json; its item
// `default` keeps the empty parameter: resources/design.json).
std::string selected_design(const std::string& design, const char* packaged_name);
// Reads and validates the design (read_design); throws DesignError naming the file and the
// reason, also for more than kMaxRotors rotors (the FMUs have 12 rotor channels).
Design load_design(const std::string& parameter, const std::string& resource_dir);
// The last design parsed, parsed again only when the file's text differs: the glue
// initialises a model again whenever a parameter changes in initialisation mode, and both
// the packaged resources/design.json and a design under resources/designs/ are often the
// same text.
class DesignCache {
 public:
  // load_design(), or the design it returned for the same text; the reference holds until
  // the next load.
  const Design& load(const std::string& parameter, const std::string& resource_dir);
  // How many times load() parsed a design text so far.
  int parses() const { return parses_; }

 private:
  std::string text_;
  std::optional<Design> design_;
  int parses_ = 0;
};

// "design '<path>' (<name>, <n> rotors)": how the adapters log the design they loaded.
std::string design_summary(const std::string& parameter, const std::string& resource_dir,
                           const Design& design);

}  // namespace aerowrench::fmu
