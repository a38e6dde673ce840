// For parsers that only take a path: each fuzz input is written to one file in a
// per-process directory under $TMPDIR (or /tmp), removed at exit.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace aerowrench::fuzz {

class InputFile {
 public:
  InputFile(const char* target, const char* file_name) {
    const char* base = std::getenv("TMPDIR");
    folder_ = std::filesystem::path(base && *base ? base : "/tmp") /
              (std::string("aw-fuzz-") + target + "-" + std::to_string(getpid()));
    std::filesystem::create_directories(folder_);
    path_ = folder_ / file_name;
  }
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(folder_, ignored);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Replaces the file's content with `data`; aborts when the file cannot be written.
  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    if (f == nullptr || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) std::abort();
    return path_;
  }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  std::filesystem::path path_;
};

}  // namespace aerowrench::fuzz
