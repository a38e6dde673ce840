// load_system on a file holding arbitrary bytes: an .ssp zip archive (unzipped into a
// temporary folder) or a bare .ssd. Only std::runtime_error may come out.
#include "fuzz_input_file.hpp"
#include "ssp_system.hpp"

#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const aerowrench::fuzz::InputFile file("ssp", "system.ssp");
  try {
    (void)aerowrench::cosim::load_system(file.write(data, size));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
