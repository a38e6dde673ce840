// parse_model_description on arbitrary bytes: only std::runtime_error may come out.
#include "model_description.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto md = aerowrench::cosim::parse_model_description(text, "fuzz.xml");
    for (const auto& v : md.variables) {
      (void)aerowrench::cosim::settable_before_initialization(v);
      (void)md.find(v.name);
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
