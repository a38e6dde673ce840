#include "csv_writer.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

using namespace aerowrench::cosim;

namespace {
std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST(CsvWriter, WritesHeaderAndShortestRoundTripNumbers) {
  TempDir dir;
  const auto file = dir.path() / "r.csv";
  {
    CsvWriter csv(file, {"a.x", "b.y"});
    EXPECT_EQ(slurp(file), "time,a.x,b.y\n");  // the header is on disk at once
    const double row1[] = {0.1, -3.0};
    const double row2[] = {1.0 / 3.0, 1e-300};
    csv.write_row(0.0, row1);
    csv.write_row(0.001, row2);
    csv.flush();
    EXPECT_EQ(slurp(file), "time,a.x,b.y\n0,0.1,-3\n0.001,0.3333333333333333,1e-300\n");
  }
  EXPECT_DOUBLE_EQ(std::stod("0.3333333333333333"), 1.0 / 3.0);
  EXPECT_THROW(CsvWriter(dir.path() / "no/such/dir.csv", {}), std::runtime_error);
}

TEST(CsvWriter, QuotesHeaderNamesPerRfc4180) {
  std::string line;
  append_csv_field(line, "A[1,2]");
  line += ',';
  append_csv_field(line, "say \"hi\"");
  line += ',';
  append_csv_field(line, "plain.y");
  EXPECT_EQ(line, "\"A[1,2]\",\"say \"\"hi\"\"\",plain.y");
  TempDir dir;
  const auto file = dir.path() / "q.csv";
  {
    CsvWriter csv(file, {"c,1.A[1,2]", "b\nc.y"});
    csv.close();
  }
  EXPECT_EQ(slurp(file), "time,\"c,1.A[1,2]\",\"b\nc.y\"\n");
}

TEST(CsvWriter, ADeviceIsNoCsvFile) {
  try {
    CsvWriter csv("/dev/full", {"a.x"});
    ADD_FAILURE() << "opened /dev/full";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write CSV file /dev/full: not a regular file");
  }
}
