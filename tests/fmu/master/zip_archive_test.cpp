#include "zip_archive.hpp"
#include "error_text.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace aerowrench::cosim;

namespace {

std::uint32_t crc32(const std::string& data) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (const unsigned char byte : data) {
    crc ^= byte;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put(std::string& out, std::uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out += static_cast<char>((value >> (8 * i)) & 0xFF);
}

// A stored (uncompressed) zip archive of the given entries, written by hand (APPNOTE 4.3)
// so that entry names libzip's writer would refuse are possible.
void write_zip(const std::filesystem::path& file,
               const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string body, directory;
  for (const auto& [name, data] : entries) {
    const auto offset = static_cast<std::uint32_t>(body.size());
    std::string common;
    put(common, 20, 2);  // version needed
    put(common, 0, 2);   // flags
    put(common, 0, 2);   // stored
    put(common, 0, 4);   // time, date
    put(common, crc32(data), 4);
    put(common, static_cast<std::uint32_t>(data.size()), 4);
    put(common, static_cast<std::uint32_t>(data.size()), 4);
    put(common, static_cast<std::uint32_t>(name.size()), 2);
    put(common, 0, 2);  // extra length
    put(body, 0x04034b50, 4);
    body += common + name + data;
    put(directory, 0x02014b50, 4);
    put(directory, 20, 2);  // version made by
    directory += common;
    put(directory, 0, 2);  // comment length
    put(directory, 0, 2);  // disk
    put(directory, 0, 2);  // internal attributes
    put(directory, 0, 4);  // external attributes
    put(directory, offset, 4);
    directory += name;
  }
  std::string end;
  put(end, 0x06054b50, 4);
  put(end, 0, 4);
  put(end, static_cast<std::uint32_t>(entries.size()), 2);
  put(end, static_cast<std::uint32_t>(entries.size()), 2);
  put(end, static_cast<std::uint32_t>(directory.size()), 4);
  put(end, static_cast<std::uint32_t>(body.size()), 4);
  put(end, 0, 2);
  std::ofstream(file, std::ios::binary) << body << directory << end;
}

std::string error_of(const std::filesystem::path& archive, const std::filesystem::path& to,
                     const ZipLimits& limits = {}) {
  return aerowrench::test::error_text<std::runtime_error>(
      [&] { extract_zip(archive, to, limits); });
}

}  // namespace

TEST(ZipArchive, HandWrittenArchiveExtractsExactly) {
  TempDir dir;
  const auto zip = dir.path() / "ok.zip";
  write_zip(zip, {{"a.txt", "hello"}, {"sub/b.txt", "0123456789"}});
  ASSERT_TRUE(is_zip_file(zip));
  extract_zip(zip, dir.path() / "out");
  std::ifstream a(dir.path() / "out/a.txt"), b(dir.path() / "out/sub/b.txt");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), "hello");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(b), {}), "0123456789");
}

// Zip slip: an entry may not leave the destination, by an absolute name or by "..".
TEST(ZipArchive, EntriesEscapingTheDestinationAreErrorsNamingArchiveAndEntry) {
  TempDir dir;
  for (const std::string name :
       {"../escape.txt", "/tmp/aw-zip-slip.txt", "a/../../escape.txt", "a/.."}) {
    const auto zip = dir.path() / "slip.zip";
    write_zip(zip, {{"fine.txt", "x"}, {name, "evil"}});
    EXPECT_EQ(error_of(zip, dir.path() / "out"), "zip archive " + zip.string() +
                                                     " has an unsafe entry name '" + name +
                                                     "' (absolute or with a '..' component)");
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "escape.txt"));
  EXPECT_FALSE(std::filesystem::exists("/tmp/aw-zip-slip.txt"));
}

TEST(ZipArchive, EntryCountAndTotalSizeAreCapped) {
  TempDir dir;
  const auto zip = dir.path() / "three.zip";
  write_zip(
      zip,
      {{"a", std::string(100, 'a')}, {"b", std::string(100, 'b')}, {"c", std::string(100, 'c')}});
  ZipLimits limits;
  limits.max_entries = 2;
  EXPECT_EQ(error_of(zip, dir.path() / "o1", limits),
            "zip archive " + zip.string() + " has 3 entries, more than 2");
  limits = {};
  limits.max_total_bytes = 250;  // a + b = 200 bytes fit, c brings 300
  EXPECT_EQ(error_of(zip, dir.path() / "o2", limits),
            "zip archive " + zip.string() + " unpacks to more than 250 bytes at entry 'c'");
  limits.max_total_bytes = 300;
  EXPECT_EQ(error_of(zip, dir.path() / "o3", limits), "no error");
  // The defaults: 10000 entries, 1 GiB.
  EXPECT_EQ(ZipLimits{}.max_entries, 10000);
  EXPECT_EQ(ZipLimits{}.max_total_bytes, 1073741824u);
}
