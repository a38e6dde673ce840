// parse_design on arbitrary bytes: only DesignError may come out, and a design that parses
// survives the round trip design_to_json -> parse_design unchanged.
#include "aerowrench/design/design.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::string first;
  try {
    first = aerowrench::design_to_json(aerowrench::parse_design(text, "fuzz.json"));
  } catch (const aerowrench::DesignError&) {
    return 0;
  }
  try {
    const std::string second =
        aerowrench::design_to_json(aerowrench::parse_design(first, "round-trip.json"));
    if (second != first) {
      std::fprintf(stderr, "round trip changed the design:\n%s\n---\n%s\n", first.c_str(),
                   second.c_str());
      std::abort();
    }
  } catch (const aerowrench::DesignError& e) {
    std::fprintf(stderr, "a written design does not read back: %s\n", e.what());
    std::abort();
  }
  return 0;
}
