#include "output_path.hpp"
#include "temp_dir.hpp"

#include <sys/stat.h>

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

using namespace aerowrench::cosim;

namespace {
std::string refusal(const std::filesystem::path& path,
                    const std::vector<std::filesystem::path>& inputs) {
  try {
    check_output_path(path, "CSV file", inputs);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(OutputPath, RefusesInputsDevicesFifosAndFolders) {
  TempDir dir;
  const auto input = dir.path() / "sys.ssp";
  std::ofstream(input) << "zip";
  const auto link = dir.path() / "link.csv";
  std::filesystem::create_symlink(input, link);
  const auto device_link = dir.path() / "null.csv";
  std::filesystem::create_symlink("/dev/null", device_link);
  const auto fifo = dir.path() / "fifo.csv";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(refusal(input, {input}), "CSV file " + input.string() + " is the input " +
                                         input.string() + "; writing it would destroy the input");
  EXPECT_NE(refusal(link, {input}).find("is the input"), std::string::npos);
  EXPECT_EQ(refusal(device_link, {}),
            "CSV file " + device_link.string() + " is a device; give a regular file");
  EXPECT_EQ(refusal(fifo, {}), "CSV file " + fifo.string() + " is a FIFO; give a regular file");
  EXPECT_EQ(refusal(dir.path(), {}),
            "CSV file " + dir.path().string() + " is a directory; give a regular file");
  EXPECT_EQ(refusal(dir.path() / "new.csv", {input}), "");
  EXPECT_EQ(refusal(input, {dir.path() / "other.ssp"}), "");
}

TEST(OutputPath, OpeningAFifoDoesNotWaitForAReader) {
  TempDir dir;
  const auto fifo = dir.path() / "fifo.csv";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROW(open_output_file(fifo, "CSV file"), std::runtime_error);  // ENXIO at once
}
