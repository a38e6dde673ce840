#include "aerowrench/design/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace aerowrench {

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw OutputError(path + ": " + why);
}

std::string errno_text(int error) { return std::strerror(error); }

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// The file the output goes to: `path`, or the target of the symlink `path`.
std::string resolved_target(const std::string& path) {
  struct stat link {};
  if (lstat(path.c_str(), &link) != 0 || !S_ISLNK(link.st_mode)) return path;
  char* real = realpath(path.c_str(), nullptr);
  if (real == nullptr)
    fail(path, "a symlink whose target cannot be resolved (" + errno_text(errno) +
                   "); refusing to write");
  const std::string target = real;
  std::free(real);
  return target;
}

void write_all(int fd, const std::string& text, const std::string& path) {
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0 && errno == EINTR) continue;
    if (written <= 0) fail(path, "write failed: " + errno_text(written < 0 ? errno : ENOSPC));
    data += written;
    left -= static_cast<std::size_t>(written);
  }
}

}  // namespace

void check_output_path(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) fail(path, "empty output path");
  struct stat target {};
  if (stat(path.c_str(), &target) != 0) {
    if (errno != ENOENT) fail(path, "cannot be examined: " + errno_text(errno));
    struct stat link {};
    if (lstat(path.c_str(), &link) == 0)
      fail(path, "a dangling symlink; refusing to write through it");
    return;
  }
  if (!S_ISREG(target.st_mode))
    fail(path, std::string("is ") + kind_of(target.st_mode) +
                   ", not a regular file; refusing to write it");
  for (const std::string& input : inputs) {
    struct stat in {};
    if (stat(input.c_str(), &in) == 0 && in.st_dev == target.st_dev && in.st_ino == target.st_ino)
      fail(path, "is the input " + input + "; refusing to overwrite it");
  }
}

void write_output_file(const std::string& path, const std::string& text,
                       const std::vector<std::string>& inputs) {
  check_output_path(path, inputs);
  const std::string target = resolved_target(path);
  std::string temporary = target + ".XXXXXX";
  const int fd = mkstemp(temporary.data());
  if (fd < 0) fail(path, "cannot create a temporary file beside it: " + errno_text(errno));
  try {
    const mode_t mask = umask(0);
    umask(mask);
    if (fchmod(fd, 0666 & ~mask) != 0) fail(path, "cannot set the file mode: " + errno_text(errno));
    write_all(fd, text, path);
    if (fsync(fd) != 0) fail(path, "write failed: " + errno_text(errno));
  } catch (...) {
    ::close(fd);
    std::remove(temporary.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    fail(path, "write failed at close: " + errno_text(error));
  }
  if (std::rename(temporary.c_str(), target.c_str()) != 0) {
    const int error = errno;
    std::remove(temporary.c_str());
    fail(path, "cannot rename the temporary file into place: " + errno_text(error));
  }
}

}  // namespace aerowrench
