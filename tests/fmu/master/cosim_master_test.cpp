#include "cosim_master.hpp"
#include "error_text.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

using namespace aerowrench::cosim;

namespace {

std::string error_of(const MasterOptions& options) {
  return aerowrench::test::error_text<std::exception>(
      [&] { CoSimulation sim(options, [](const std::string&) {}); });
}

}  // namespace

// two_lags.ssp runs 0..1 s at h = 0.01 s; its one connection is A.y -> B.u.
TEST(CoSimulation, ConnectionDelayLongerThanTheRunIsAnError) {
  TempDir dir;
  MasterOptions options;
  options.system_file = AW_TEST_SSP;
  options.csv_file = dir.path() / "out.csv";
  options.progress = false;
  options.delays = {{"B", "u", "1"}};  // exactly the run: allowed, 100 steps
  EXPECT_EQ(error_of(options), "no error");
  options.delays = {{"B", "u", "1.004"}};  // rounds to 100 steps: allowed (with a warning)
  EXPECT_EQ(error_of(options), "no error");
  options.delays = {{"B", "u", "1.006"}};  // 101 steps
  EXPECT_EQ(error_of(options), "connection into B.u: delay 1.006 s is longer than the run (1 s)");
  options.delays = {{"B", "u", "1.5"}};
  EXPECT_EQ(error_of(options), "connection into B.u: delay 1.5 s is longer than the run (1 s)");
  options.delays = {{"B", "u", "1e300"}};  // would have been a ring of 1e302 values
  EXPECT_EQ(error_of(options), "connection into B.u: delay 1e+300 s is longer than the run (1 s)");
  options.delays.clear();
  options.stop_time = 0.5;
  options.delays = {{"B", "u", "0.51"}};
  EXPECT_EQ(error_of(options), "connection into B.u: delay 0.51 s is longer than the run (0.5 s)");
}
