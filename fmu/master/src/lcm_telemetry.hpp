// LCM telemetry: per component one aerowrench.signals_t message (lcm/signals_t.lcm) on
// channel <prefix><component>, carrying the selected output columns of that component.
#pragma once

#include <lcm/lcm.h>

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
  // std::runtime_error naming the URL when LCM cannot create it.
  LcmTelemetry(const std::string& url, std::string channel_prefix, std::vector<TelemetryGroup> groups);
  ~LcmTelemetry();
  LcmTelemetry(const LcmTelemetry&) = delete;
  LcmTelemetry& operator=(const LcmTelemetry&) = delete;

  void publish(double sim_time_s, const double* row);
  lcm_t* handle() const { return lcm_; }

private:
  struct Channel {
    std::string name;
    std::vector<const char*> names;
    std::vector<double> values;
    std::vector<unsigned char> buffer;
  };
  lcm_t* lcm_ = nullptr;
  std::vector<TelemetryGroup> groups_;
  std::vector<Channel> channels_;
};

}  // namespace aerowrench::cosim
