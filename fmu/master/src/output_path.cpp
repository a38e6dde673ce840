#include "output_path.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

const char* special_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return nullptr;
}

}  // namespace

void check_output_path(const std::filesystem::path& path, const std::string& what,
                       const std::vector<std::filesystem::path>& inputs) {
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) return;  // created by the open
  if (const char* kind = special_kind(target.st_mode)) {
    throw std::invalid_argument(what + " " + path.string() + " is " + kind +
                                "; give a regular file");
  }
  for (const auto& input : inputs) {
    struct stat in {};
    if (::stat(input.c_str(), &in) == 0 && in.st_dev == target.st_dev &&
        in.st_ino == target.st_ino) {
      throw std::invalid_argument(what + " " + path.string() + " is the input " + input.string() +
                                  "; writing it would destroy the input");
    }
  }
}

int open_output_file(const std::filesystem::path& path, const std::string& what) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_NONBLOCK | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw std::runtime_error("cannot write " + what + " " + path.string() + ": " +
                             std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) ||
      ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK) != 0) {
    ::close(fd);
    throw std::runtime_error("cannot write " + what + " " + path.string() + ": not a regular file");
  }
  return fd;
}

size_t write_fully(int fd, const char* data, size_t size, std::string& cause) {
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, data + written, size - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      cause = n < 0 ? std::strerror(errno) : "nothing was written";
      break;
    }
    written += static_cast<size_t>(n);
  }
  return written;
}

}  // namespace aerowrench::cosim
