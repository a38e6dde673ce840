// LCM telemetry: per component one aerowrench.signals_t message (lcm/signals_t.lcm) on
// channel <prefix><component>, carrying the selected output columns of that component.
// A file:// log is watched (LcmLogFile): a write LCM could not make is an error naming the log.
#pragma once

#include "lcm_log_file.hpp"

#include <lcm/lcm.h>

#include <optional>

#include <string>
#include <vector>

namespace aerowrench::cosim {

struct TelemetryGroup {
  std::string component;
  std::vector<std::string> names;  // variable names
  std::vector<size_t> columns;     // indices into the row passed to publish()
};

class LcmTelemetry {
 public:
  // `url` is an LCM provider URL (udpm://, file://...?mode=w, memq://). Throws
  // std::runtime_error naming the URL when LCM cannot create it, std::invalid_argument
  // naming the component when a channel name is longer than LCM allows.
  LcmTelemetry(const std::string& url, std::string channel_prefix,
               std::vector<TelemetryGroup> groups);
  ~LcmTelemetry();
  LcmTelemetry(const LcmTelemetry&) = delete;
  LcmTelemetry& operator=(const LcmTelemetry&) = delete;

  // Throws std::runtime_error naming the channel or the log file when publishing fails.
  void publish(double sim_time_s, const double* row);
  // Counts one message another publisher (a telemetry extension) sent through handle().
  void published_other();
  // Closes LCM; throws std::runtime_error naming the log file when not every event reached it.
  void close();
  lcm_t* handle() const { return lcm_; }

 private:
  struct Channel {
    std::string name;
    std::vector<const char*> names;
    std::vector<double> values;
    std::vector<unsigned char> buffer;
  };
  lcm_t* lcm_ = nullptr;
  std::optional<LcmLogFile> log_;
  std::vector<TelemetryGroup> groups_;
  std::vector<Channel> channels_;
};

}  // namespace aerowrench::cosim
