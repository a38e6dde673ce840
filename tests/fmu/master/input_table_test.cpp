#include "input_table.hpp"
#include "error_text.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

using namespace aerowrench::cosim;

namespace {

std::filesystem::path write(const TempDir& dir, const std::string& text) {
  const auto file = dir.path() / "in.csv";
  std::ofstream(file) << text;
  return file;
}

std::string error_of(const std::filesystem::path& file) {
  return aerowrench::test::error_text<std::runtime_error>([&] { read_input_table(file); });
}

}  // namespace

TEST(InputTable, InterpolatesRealsAndHoldsTheRest) {
  TempDir dir;
  const InputTable t = read_input_table(write(dir, "time,u,\"n,1\"\n0,0,1\n1,2,5\r\n\n3,2,7\n"));
  ASSERT_EQ(t.columns, (std::vector<std::string>{"u", "n,1"}));
  EXPECT_EQ(table_value(t, 0, -1.0, true), 0.0);  // before the first row: the first row's
  EXPECT_EQ(table_value(t, 0, 0.25, true), 0.5);
  EXPECT_EQ(table_value(t, 0, 1.0, true), 2.0);
  EXPECT_EQ(table_value(t, 0, 9.0, true), 2.0);  // after the last: the last's
  EXPECT_EQ(table_value(t, 1, 0.99, false), 1.0);
  EXPECT_EQ(table_value(t, 1, 1.0, false), 5.0);
  EXPECT_EQ(table_value(t, 1, 3.0 - 1e-15, false), 7.0);  // within 1e-12 of a row's time
  EXPECT_EQ(table_value(t, 1, 9.0, false), 7.0);
}

TEST(InputTable, ATimeGivenTwiceIsAStep) {
  TempDir dir;
  const InputTable t = read_input_table(write(dir, "time,u\n0,0\n1,0\n1,4\n2,6\n"));
  EXPECT_EQ(table_value(t, 0, 0.5, true), 0.0);
  EXPECT_EQ(table_value(t, 0, 1.0, true), 4.0);
  EXPECT_EQ(table_value(t, 0, 1.5, true), 5.0);
}

TEST(InputTable, ErrorsNameTheFileAndLine) {
  TempDir dir;
  const std::string f = (dir.path() / "in.csv").string();
  EXPECT_EQ(error_of(write(dir, "time,u\n0,0\n2,1\n1,3\n")),
            f + " line 4: time 1 is before the previous row's; times must not decrease");
  EXPECT_EQ(error_of(write(dir, "t,u\n0,0\n")),
            f + " line 1: the first column must be 'time', not 't'");
  EXPECT_EQ(error_of(write(dir, "time,u\n0,x\n")),
            f + " line 2, column 'u': 'x' is not a finite number");
  EXPECT_EQ(error_of(write(dir, "time,u\n0,nan\n")),
            f + " line 2, column 'u': 'nan' is not a finite number");
  EXPECT_EQ(error_of(write(dir, "time,u\n0\n")), f + " line 2: 1 fields, the header has 2");
  EXPECT_EQ(error_of(write(dir, "time,u\n")), f + ": no rows after the header");
  EXPECT_EQ(error_of(dir.path() / "none.csv"),
            "cannot open the input file " + (dir.path() / "none.csv").string());
}
