// Where the tests find the repository's files, and the one loader of its reference designs
// (design/designs/<name>.json). Needs AEROWRENCH_SOURCE_DIR (aerowrench_test_designs sets it).
#pragma once

#include <string>

#include "aerowrench/design/design.hpp"

inline std::string source_path(const std::string& relative) {
  return std::string(AEROWRENCH_SOURCE_DIR) + "/" + relative;
}

namespace aerowrench::test {

// `name` without ".json", e.g. "park_kim_table1".
inline std::string reference_design_path(const std::string& name) {
  return source_path("design/designs/" + name + ".json");
}

inline Design reference_design(const std::string& name) {
  return read_design(reference_design_path(name));
}

}  // namespace aerowrench::test
