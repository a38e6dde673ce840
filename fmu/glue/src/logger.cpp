#include "aerowrench/fmu/logger.hpp"

#include <cstring>
#include <utility>

namespace aerowrench::fmu {

Logger::Logger(fmi2CallbackLogger callback, fmi2ComponentEnvironment environment,
               std::string instance_name, bool logging_on)
    : callback_(callback), environment_(environment), instance_name_(std::move(instance_name)) {
  enabled_.fill(logging_on);
}

bool Logger::set_categories(bool on, size_t count, const fmi2String names[], std::string* unknown) {
  if (count == 0) {
    enabled_.fill(on);
    return true;
  }
  if (names == nullptr) {
    *unknown = "(null category list)";
    return false;
  }
  bool all_known = true;
  for (size_t i = 0; i < count; ++i) {
    bool known = false;
    for (size_t c = 0; c < kLogCategoryNames.size(); ++c) {
      if (names[i] != nullptr && std::strcmp(names[i], kLogCategoryNames[c]) == 0) {
        enabled_[c] = on;
        known = true;
      }
    }
    if (!known && all_known) {
      *unknown = names[i] == nullptr ? "(null)" : names[i];
      all_known = false;
    }
  }
  return all_known;
}

void Logger::log(fmi2Status status, LogCategory category, const std::string& message) const {
  const bool always = status == fmi2Error || status == fmi2Fatal;
  if (callback_ == nullptr || !(always || enabled(category))) return;
  // The logger treats the message as a printf format: escape '%'.
  std::string escaped;
  escaped.reserve(message.size());
  for (char ch : message) {
    escaped += ch;
    if (ch == '%') escaped += '%';
  }
  callback_(environment_, instance_name_.c_str(), status,
            kLogCategoryNames[static_cast<int>(category)], escaped.c_str());
}

}  // namespace aerowrench::fmu
