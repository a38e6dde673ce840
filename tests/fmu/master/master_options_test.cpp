#include "master_options.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

using namespace aerowrench::cosim;

namespace {
std::optional<MasterOptions> parse(std::vector<const char*> args) {
  args.insert(args.begin(), "aerowrench-cosim");
  return parse_command_line(static_cast<int>(args.size()), args.data());
}
}  // namespace

TEST(MasterOptions, ParsesEveryOption) {
  const auto o = parse({"sys.ssp", "-o", "r.csv", "--start", "1", "--stop", "2.5", "--step", "1e-3",
                        "--algorithm", "jacobi", "--order", "b,a", "--set", "plant.motor.tau=0.05",
                        "--delay", "ctrl.x=0.01", "--output", "a.*,b.y", "--output", "c.z",
                        "--lcm", "memq://", "--lcm-rate", "100", "--lcm-prefix", "P_", "--no-progress", "-v"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->system_file, "sys.ssp");
  EXPECT_EQ(o->csv_file, "r.csv");
  EXPECT_DOUBLE_EQ(*o->start_time, 1.0);
  EXPECT_DOUBLE_EQ(*o->stop_time, 2.5);
  EXPECT_DOUBLE_EQ(*o->step_size, 1e-3);
  EXPECT_EQ(*o->algorithm, Algorithm::Jacobi);
  EXPECT_EQ(o->order, (std::vector<std::string>{"b", "a"}));
  ASSERT_EQ(o->overrides.size(), 1u);
  EXPECT_EQ(o->overrides[0].component, "plant");
  EXPECT_EQ(o->overrides[0].variable, "motor.tau");
  EXPECT_EQ(o->overrides[0].value, "0.05");
  EXPECT_EQ(o->delays[0].variable, "x");
  EXPECT_EQ(o->outputs, (std::vector<std::string>{"a.*", "b.y", "c.z"}));
  EXPECT_EQ(*o->lcm_url, "memq://");
  EXPECT_DOUBLE_EQ(o->lcm_rate_hz, 100.0);
  EXPECT_EQ(o->lcm_prefix, "P_");
  EXPECT_FALSE(o->progress);
  EXPECT_TRUE(o->verbose);
}

TEST(MasterOptions, DefaultsAndErrors) {
  const auto o = parse({"sys.ssd"});
  ASSERT_TRUE(o);
  EXPECT_EQ(o->csv_file, "results.csv");
  EXPECT_FALSE(o->algorithm.has_value());
  EXPECT_DOUBLE_EQ(o->lcm_rate_hz, 50.0);
  EXPECT_EQ(parse_algorithm("gauss-seidel"), Algorithm::GaussSeidel);
  EXPECT_THROW(parse_algorithm("newton"), std::invalid_argument);
  EXPECT_THROW(parse({}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "b.ssp"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--step"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--step", "fast"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--set", "novalue"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--set", "nodot=1"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--lcm-rate", "0"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--lcm-rate", "inf"}), std::invalid_argument);
  EXPECT_THROW(parse({"a.ssp", "--bogus"}), std::invalid_argument);
}
