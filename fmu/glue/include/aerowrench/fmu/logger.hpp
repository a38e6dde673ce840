// Log categories of the FMUs (modelDescription <LogCategories>) and the forwarding to the
// master's fmi2CallbackLogger. Error and fatal messages are always forwarded; the others only
// when their category is enabled (fmi2Instantiate loggingOn, fmi2SetDebugLogging).
#pragma once

#include <array>
#include <string>

#include "fmi2FunctionTypes.h"

namespace aerowrench::fmu {

enum class LogCategory { Events, Warning, Error, Fatal, Calls, Count };

constexpr std::array<const char*, static_cast<int>(LogCategory::Count)> kLogCategoryNames = {
    "logEvents", "logStatusWarning", "logStatusError", "logStatusFatal", "logCalls"};

class Logger {
 public:
  Logger(fmi2CallbackLogger callback, fmi2ComponentEnvironment environment,
         std::string instance_name, bool logging_on);

  // Enables or disables categories; returns false and names the first unknown one.
  bool set_categories(bool on, size_t count, const fmi2String names[], std::string* unknown);
  bool enabled(LogCategory c) const { return enabled_[static_cast<int>(c)]; }
  void log(fmi2Status status, LogCategory category, const std::string& message) const;
  const std::string& instance_name() const { return instance_name_; }

 private:
  fmi2CallbackLogger callback_;
  fmi2ComponentEnvironment environment_;
  std::string instance_name_;
  std::array<bool, static_cast<int>(LogCategory::Count)> enabled_{};
};

}  // namespace aerowrench::fmu
