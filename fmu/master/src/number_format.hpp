// Shortest decimal text that reads back to the same double (std::to_chars); shared by the
// CSV writer and the LCM log reader so that a round trip reproduces the text exactly.
#pragma once

#include <charconv>
#include <string>

namespace aerowrench::cosim {

inline void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace aerowrench::cosim
