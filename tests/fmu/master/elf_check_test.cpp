#include "elf_check.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

using namespace aerowrench::cosim;

namespace {
// This test program (a position-independent executable: an ELF shared object) cut to `size`.
std::filesystem::path cut_copy(const TempDir& dir, size_t size) {
  std::ifstream in("/proc/self/exe", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto file = dir.path() / ("cut" + std::to_string(size) + ".so");
  std::ofstream(file, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(std::min(size, bytes.size())));
  return file;
}

std::string fault(const std::filesystem::path& file) {
  try {
    check_shared_library(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ElfCheck, AWholeLibraryPassesAndATruncatedOneNamesTheFault) {
  TempDir dir;
  const size_t size = std::filesystem::file_size("/proc/self/exe");
  EXPECT_EQ(fault(cut_copy(dir, size)), "");
  EXPECT_NE(fault(cut_copy(dir, 10)).find("not an ELF file (10 bytes)"), std::string::npos);
  EXPECT_NE(fault(cut_copy(dir, 100)).find("program header table lies beyond the end of the file"),
            std::string::npos);
  EXPECT_NE(fault(cut_copy(dir, size / 2)).find("beyond the end of the file"), std::string::npos);
  EXPECT_NE(
      fault(cut_copy(dir, size - 1)).find("section header table lies beyond the end of the file"),
      std::string::npos);
  const auto text = dir.path() / "text.so";
  std::ofstream(text) << "#!/bin/sh\n";
  EXPECT_NE(fault(text).find("not an ELF file"), std::string::npos);
}
