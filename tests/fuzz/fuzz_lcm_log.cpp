// aerowrench-lcm2csv on a log file holding arbitrary bytes, CSV to /dev/null. Its own
// messages on stderr are muted during the call; sanitizer reports still reach stderr.
#include "fuzz_input_file.hpp"

#include <fcntl.h>
#include <sanitizer/common_interface_defs.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

int aw_lcm2csv_main(int argc, char** argv);

namespace {

int saved_stderr = -1;
int dev_null = -1;

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  saved_stderr = dup(2);
  dev_null = open("/dev/null", O_WRONLY);
  if (saved_stderr < 0 || dev_null < 0) std::abort();
  __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<intptr_t>(saved_stderr)));
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const aerowrench::fuzz::InputFile file("lcm", "run.lcmlog");
  std::string log = file.write(data, size).string();
  std::string program = "aerowrench-lcm2csv", out_flag = "-o", out = "/dev/null";
  char* argv[] = {program.data(), log.data(), out_flag.data(), out.data(), nullptr};
  const bool verbose = std::getenv("AW_FUZZ_VERBOSE") != nullptr;
  if (!verbose) dup2(dev_null, 2);
  const int status = aw_lcm2csv_main(4, argv);
  if (!verbose) dup2(saved_stderr, 2);
  if (status != 0 && status != 2) std::abort();
  return 0;
}
