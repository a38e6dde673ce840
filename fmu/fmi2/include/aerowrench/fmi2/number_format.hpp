// Numbers as text: the shortest decimal that reads back to the same double (std::to_chars;
// 2147483647, not 2.14748e+09). Used for values in messages, CSV files and logs, so that a
// round trip reproduces the text exactly.
#pragma once

#include <charconv>
#include <string>

namespace aerowrench::fmi2 {

inline void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

inline std::string number_text(double value) {
  std::string text;
  append_number(text, value);
  return text;
}

}  // namespace aerowrench::fmi2
