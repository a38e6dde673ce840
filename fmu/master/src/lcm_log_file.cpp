#include "lcm_log_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <fstream>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

constexpr std::size_t kEventHeaderBytes = 28;  // sync, event number, timestamp, two lengths
constexpr std::uintmax_t kBufferSlackBytes = 1 << 16;

std::uintmax_t size_of(const std::filesystem::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<std::uintmax_t>(st.st_size) : 0;
}

std::uint32_t big_endian_u32(const unsigned char* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         p[3];
}

struct EventWalk {
  long events = 0;
  std::uintmax_t whole_bytes = 0;  // end of the last whole event
};

// Counts the whole events from the start of the file; stops at the first torn or foreign one.
EventWalk walk_events(const std::filesystem::path& path) {
  EventWalk walk;
  std::ifstream in(path, std::ios::binary);
  const std::uintmax_t size = size_of(path);
  std::array<unsigned char, kEventHeaderBytes> header{};
  while (walk.whole_bytes + kEventHeaderBytes <= size) {
    in.seekg(static_cast<std::streamoff>(walk.whole_bytes));
    if (!in.read(reinterpret_cast<char*>(header.data()), header.size())) break;
    if (big_endian_u32(header.data()) != 0xEDA1DA01u) break;
    const std::uintmax_t end = walk.whole_bytes + kEventHeaderBytes +
                               big_endian_u32(header.data() + 20) +
                               big_endian_u32(header.data() + 24);
    if (end > size) break;
    walk.whole_bytes = end;
    ++walk.events;
  }
  return walk;
}

}  // namespace

std::optional<std::filesystem::path> lcm_log_path(const std::string& url) {
  const std::string scheme = "file://";
  if (url.compare(0, scheme.size(), scheme) != 0) return std::nullopt;
  const size_t query = url.find('?');
  const std::string path = url.substr(
      scheme.size(), query == std::string::npos ? std::string::npos : query - scheme.size());
  const std::string options = query == std::string::npos ? "" : "&" + url.substr(query + 1) + "&";
  const bool writes = options.find("&mode=w&") != std::string::npos ||
                      options.find("&mode=a&") != std::string::npos;
  if (!writes || path.empty()) return std::nullopt;
  return std::filesystem::path(path);
}

LcmLogFile::LcmLogFile(std::filesystem::path path) : path_(std::move(path)) {
  const EventWalk before = walk_events(path_);
  initial_bytes_ = before.whole_bytes;
  initial_events_ = before.events;
}

void LcmLogFile::published(std::size_t channel_bytes, std::size_t data_bytes) {
  own_bytes_ += kEventHeaderBytes + channel_bytes + data_bytes;
  ++events_;
}

void LcmLogFile::check_growth() const {
  const std::uintmax_t size = size_of(path_);
  if (size + kBufferSlackBytes < initial_bytes_ + own_bytes_) {
    throw std::runtime_error("cannot write LCM log " + path_.string() + ": it holds " +
                             std::to_string(size) + " bytes of the " +
                             std::to_string(initial_bytes_ + own_bytes_) +
                             " published (a write failed: is the disk full?)");
  }
}

void LcmLogFile::check_closed() const {
  const EventWalk walk = walk_events(path_);
  const bool torn = size_of(path_) != walk.whole_bytes;
  if (torn && ::truncate(path_.c_str(), static_cast<off_t>(walk.whole_bytes)) != 0) {
    throw std::runtime_error("cannot write LCM log " + path_.string() +
                             ": its last event is torn and cannot be cut");
  }
  const long expected = initial_events_ + events_;
  if (walk.events != expected || torn) {
    throw std::runtime_error("cannot write LCM log " + path_.string() + ": it holds " +
                             std::to_string(walk.events - initial_events_) + " of the " +
                             std::to_string(events_) +
                             " events published, each whole (a write failed: is the disk full?)");
  }
}

}  // namespace aerowrench::cosim
