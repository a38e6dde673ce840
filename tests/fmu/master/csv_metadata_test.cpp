#include "csv_metadata.hpp"
#include "error_text.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <sstream>

using namespace aerowrench::cosim;

TEST(CsvMetadata, IsTheCsvwDocumentOfTheColumns) {
  CsvColumnInfo p{"plant.p_W[1]", "double", "m", "output", "say \"x\"\n"};
  CsvColumnInfo flag{"A.above_half", "boolean", "", "output", ""};
  EXPECT_EQ(csv_metadata_path("/r/run.csv"), "/r/run.csv-metadata.json");
  EXPECT_EQ(csv_metadata_json("/r/run.csv", {time_column_info(), p, flag}),
            R"({
  "@context": "http://www.w3.org/ns/csvw",
  "url": "run.csv",
  "tableSchema": {
    "columns": [
      {"name": "time", "titles": "time", "datatype": "double", "schema:unitText": "s", "dc:description": "simulation time"},
      {"name": "plant.p_W%5B1%5D", "titles": "plant.p_W[1]", "datatype": "double", "schema:unitText": "m", "https://github.com/aerowrench/cosim#causality": "output", "dc:description": "say \"x\"\u000a"},
      {"name": "A.above_half", "titles": "A.above_half", "datatype": {"base": "boolean", "format": "1|0"}, "https://github.com/aerowrench/cosim#causality": "output"}
    ]
  }
}
)");
}

TEST(CsvMetadata, AFailedWriteIsAnErrorNamingTheFile) {
  TempDir dir;
  const auto csv = dir.path() / "r.csv";
  const std::string file = csv.string() + "-metadata.json";
  EXPECT_EQ(aerowrench::test::error_text<std::runtime_error>(
                [&] { write_csv_metadata(dir.path() / "no/such/r.csv", {time_column_info()}); }),
            "cannot write CSV metadata file " + (dir.path() / "no/such/r.csv").string() +
                "-metadata.json: No such file or directory");
  // A full disk: a file size limit of 16 bytes makes the write fail (EFBIG).
  rlimit saved{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &saved), 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = saved;
  small.rlim_cur = 16;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  const std::string error = aerowrench::test::error_text<std::runtime_error>(
      [&] { write_csv_metadata(csv, {time_column_info()}); });
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(error, "cannot write CSV metadata file " + file + ": File too large");
}
