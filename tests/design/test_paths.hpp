// Where the tests find the repository's files.
#pragma once
#include <string>

inline std::string source_path(const std::string& relative) {
  return std::string(AEROWRENCH_SOURCE_DIR) + "/" + relative;
}
