#include "lcm_telemetry.hpp"

#include "aerowrench_signals_t.h"
#include "lcm_log_reader.hpp"

#include <stdexcept>

namespace aerowrench::cosim {

LcmTelemetry::LcmTelemetry(const std::string& url, std::string channel_prefix,
                           std::vector<TelemetryGroup> groups)
    : groups_(std::move(groups)) {
  for (const auto& g : groups_) {
    if (channel_prefix.size() + g.component.size() > static_cast<size_t>(kMaxLcmChannelLength)) {
      throw std::invalid_argument("LCM channel " + channel_prefix + g.component +
                                  " is longer than " + std::to_string(kMaxLcmChannelLength) +
                                  " characters");
    }
  }
  lcm_ = lcm_create(url.c_str());
  if (lcm_ == nullptr) throw std::runtime_error("LCM cannot open provider URL '" + url + "'");
  // Watched from here: LCM has emptied the file (mode=w) or kept what it holds (mode=a).
  if (const auto path = lcm_log_path(url)) log_.emplace(*path);
  channels_.resize(groups_.size());
  for (size_t g = 0; g < groups_.size(); ++g) {
    Channel& ch = channels_[g];
    ch.name = channel_prefix + groups_[g].component;
    for (const auto& n : groups_[g].names) ch.names.push_back(n.c_str());
    ch.values.assign(groups_[g].columns.size(), 0.0);
    aerowrench_signals_t msg{};
    msg.component = const_cast<char*>(groups_[g].component.c_str());
    msg.num_signals = static_cast<int32_t>(ch.values.size());
    msg.name = const_cast<char**>(ch.names.data());
    msg.value = ch.values.data();
    ch.buffer.resize(static_cast<size_t>(aerowrench_signals_t_encoded_size(&msg)));
  }
}

LcmTelemetry::~LcmTelemetry() {
  if (lcm_ != nullptr) lcm_destroy(lcm_);
}

void LcmTelemetry::published_other() {
  if (log_) log_->published_other();
}

void LcmTelemetry::close() {
  if (lcm_ == nullptr) return;
  lcm_destroy(lcm_);
  lcm_ = nullptr;
  if (log_) log_->check_closed();
}

void LcmTelemetry::publish(double sim_time_s, const double* row) {
  for (size_t g = 0; g < groups_.size(); ++g) {
    Channel& ch = channels_[g];
    for (size_t i = 0; i < ch.values.size(); ++i) ch.values[i] = row[groups_[g].columns[i]];
    aerowrench_signals_t msg{};
    msg.sim_time_s = sim_time_s;
    msg.component = const_cast<char*>(groups_[g].component.c_str());
    msg.num_signals = static_cast<int32_t>(ch.values.size());
    msg.name = const_cast<char**>(ch.names.data());
    msg.value = ch.values.data();
    const int size =
        aerowrench_signals_t_encode(ch.buffer.data(), 0, static_cast<int>(ch.buffer.size()), &msg);
    if (size < 0 || lcm_publish(lcm_, ch.name.c_str(), ch.buffer.data(),
                                static_cast<unsigned int>(size)) != 0) {
      throw std::runtime_error("LCM publish on channel " + ch.name + " failed");
    }
    if (log_) log_->published(ch.name.size(), static_cast<size_t>(size));
  }
  if (log_) log_->check_growth();
}

}  // namespace aerowrench::cosim
