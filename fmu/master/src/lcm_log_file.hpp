// The file an LCM URL file://PATH?mode=w|a writes (LCM's log provider), watched because LCM
// does not report a write that failed: the file must grow with what is published and, once
// LCM has closed it, hold every published event whole (LCM log format: a 28-byte header, the
// channel, the data).
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace aerowrench::cosim {

// The log file of a writing file:// URL; nullopt for other providers and for mode=r.
std::optional<std::filesystem::path> lcm_log_path(const std::string& url);

class LcmLogFile {
 public:
  // Records what the file already holds (mode=a appends to it).
  explicit LcmLogFile(std::filesystem::path path);

  // One event of ours was published.
  void published(std::size_t channel_bytes, std::size_t data_bytes);
  // One event of another publisher on the same LCM instance (its size is not known here).
  void published_other() { ++events_; }
  // Throws std::runtime_error naming the file when it lags the bytes we published by more
  // than LCM's stdio buffer could hold.
  void check_growth() const;
  // After LCM closed the file: cuts a torn last event and throws std::runtime_error naming
  // the file unless every published event is there, whole.
  void check_closed() const;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::uintmax_t initial_bytes_ = 0;
  long initial_events_ = 0;
  std::uintmax_t own_bytes_ = 0;
  long events_ = 0;
};

}  // namespace aerowrench::cosim
