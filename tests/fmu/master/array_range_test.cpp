#include "array_range.hpp"

#include "error_text.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

using namespace aerowrench::cosim;

namespace {
std::string error_of(const std::string& name) {
  return aerowrench::test::error_text<std::invalid_argument>(
      [&] { expand_array_range(name, "--set c." + name); });
}
}  // namespace

TEST(ArrayRange, ExpandsOneRangeKeepingTheTextAround) {
  using Names = std::vector<std::string>;
  EXPECT_EQ(expand_array_range("w[1..3]", "--output"), (Names{"w[1]", "w[2]", "w[3]"}));
  EXPECT_EQ(expand_array_range("r[9..10].speed", "--output"), (Names{"r[9].speed", "r[10].speed"}));
  EXPECT_EQ(expand_array_range("w[2..2]", "--output"), (Names{"w[2]"}));
  EXPECT_EQ(expand_array_range("w[2]", "--output"), (Names{"w[2]"}));
  EXPECT_EQ(expand_array_range("a.b", "--output"), (Names{"a.b"}));
  EXPECT_EQ(expand_array_range("m[1].x..y", "--output"), (Names{"m[1].x..y"}));
}

TEST(ArrayRange, BadRangesAreErrorsNamingTheOptionAndTheName) {
  EXPECT_EQ(error_of("w[3..1]"), "--set c.w[3..1]: reversed range (3 > 1)");
  EXPECT_EQ(error_of("w[1..x]"), "--set c.w[1..x]: the range [1..x] is not two unsigned integers");
  EXPECT_EQ(error_of("w[..2]"), "--set c.w[..2]: the range [..2] is not two unsigned integers");
  EXPECT_EQ(error_of("w[-1..2]"),
            "--set c.w[-1..2]: the range [-1..2] is not two unsigned integers");
  EXPECT_EQ(error_of("w[1..1000000]"), "--set c.w[1..1000000]: more than 100000 elements");
}
