#include "zip_archive.hpp"

#include <zip.h>

#include <array>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace aerowrench::cosim {
namespace {

struct ZipCloser {
  void operator()(zip_t* z) const { zip_discard(z); }
};
struct ZipFileCloser {
  void operator()(zip_file_t* f) const { zip_fclose(f); }
};

bool escapes(const std::filesystem::path& relative) {
  if (relative.is_absolute()) return true;
  for (const auto& part : relative) {
    if (part == "..") return true;
  }
  return false;
}

}  // namespace

bool is_zip_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::array<char, 4> magic{};
  in.read(magic.data(), magic.size());
  return in.gcount() == 4 && magic[0] == 'P' && magic[1] == 'K' && magic[2] == 3 && magic[3] == 4;
}

void extract_zip(const std::filesystem::path& archive, const std::filesystem::path& destination,
                 const ZipLimits& limits) {
  const std::string where = archive.string();
  int error_code = 0;
  std::unique_ptr<zip_t, ZipCloser> zip(zip_open(where.c_str(), ZIP_RDONLY, &error_code));
  if (!zip) {
    zip_error_t error;
    zip_error_init_with_code(&error, error_code);
    const std::string message = zip_error_strerror(&error);
    zip_error_fini(&error);
    throw std::runtime_error("cannot open zip archive " + where + ": " + message);
  }
  std::filesystem::create_directories(destination);
  const zip_int64_t count = zip_get_num_entries(zip.get(), 0);
  if (count > limits.max_entries) {
    throw std::runtime_error("zip archive " + where + " has " + std::to_string(count) +
                             " entries, more than " + std::to_string(limits.max_entries));
  }
  std::uint64_t total_bytes = 0;
  std::vector<char> buffer(1 << 16);
  for (zip_int64_t i = 0; i < count; ++i) {
    const char* raw_name = zip_get_name(zip.get(), static_cast<zip_uint64_t>(i), 0);
    if (raw_name == nullptr) {
      throw std::runtime_error("cannot read entry " + std::to_string(i) + " of " + where);
    }
    const std::string name = raw_name;
    const std::filesystem::path relative(name);
    if (escapes(relative)) {
      throw std::runtime_error("zip archive " + where + " has an unsafe entry name '" + name +
                               "' (absolute or with a '..' component)");
    }
    const std::filesystem::path target = destination / relative;
    if (!name.empty() && name.back() == '/') {
      std::filesystem::create_directories(target);
      continue;
    }
    std::filesystem::create_directories(target.parent_path());
    std::unique_ptr<zip_file_t, ZipFileCloser> entry(
        zip_fopen_index(zip.get(), static_cast<zip_uint64_t>(i), 0));
    if (!entry) {
      throw std::runtime_error("cannot open entry '" + name + "' of " + where + ": " +
                               zip_strerror(zip.get()));
    }
    std::ofstream out(target, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + target.string());
    for (;;) {
      const zip_int64_t n = zip_fread(entry.get(), buffer.data(), buffer.size());
      if (n < 0) {
        throw std::runtime_error("cannot read entry '" + name + "' of " + where + ": " +
                                 zip_file_strerror(entry.get()));
      }
      if (n == 0) break;
      total_bytes += static_cast<std::uint64_t>(n);
      if (total_bytes > limits.max_total_bytes) {
        throw std::runtime_error("zip archive " + where + " unpacks to more than " +
                                 std::to_string(limits.max_total_bytes) + " bytes at entry '" +
                                 name + "'");
      }
      out.write(buffer.data(), n);
    }
    if (!out) throw std::runtime_error("cannot write " + target.string());
  }
}

}  // namespace aerowrench::cosim
