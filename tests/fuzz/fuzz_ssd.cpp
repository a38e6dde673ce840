// parse_ssd on arbitrary bytes, relative .ssv sources resolved in an empty per-process
// folder: only std::runtime_error may come out.
#include "fuzz_input_file.hpp"
#include "ssp_system.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const aerowrench::fuzz::InputFile folder("ssd", "unused");
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)aerowrench::cosim::parse_ssd(text, folder.folder(), "fuzz.ssd");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
