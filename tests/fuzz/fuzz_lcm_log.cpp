// read_signals_log and signals_csv (aerowrench-lcm2csv's reader) on a log file holding
// arbitrary bytes: only std::runtime_error may come out.
#include "fuzz_input_file.hpp"
#include "lcm_log_reader.hpp"

#include <cstdint>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const aerowrench::fuzz::InputFile file("lcm", "run.lcmlog");
  aerowrench::cosim::SignalTable table;
  try {
    aerowrench::cosim::read_signals_log(file.write(data, size), "AEROWRENCH_", table);
  } catch (const std::runtime_error&) {
  }
  (void)aerowrench::cosim::signals_csv(table);
  return 0;
}
