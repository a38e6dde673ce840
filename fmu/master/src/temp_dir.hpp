// A temporary directory that is removed with everything in it when the object dies.
#pragma once

#include <filesystem>

namespace aerowrench::cosim {

class TempDir {
 public:
  // Creates a fresh directory under $TMPDIR (or /tmp) named <prefix>XXXXXX.
  explicit TempDir(const char* prefix = "aerowrench-cosim-");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace aerowrench::cosim
