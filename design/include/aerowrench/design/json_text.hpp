// Parsing of the project's JSON files (designs, configs) with a nesting limit: nlohmann's
// recursive copy and dump overflow the stack on inputs nested tens of thousands deep.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace aerowrench {

constexpr int kMaxJsonDepth = 64;

// Throws Error (constructible from a message) naming `source` for invalid or too deeply nested
// JSON, numbers beyond double's range included.
template <class Error>
nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  const auto limit = [&source](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth)
      throw Error(source + ": not valid JSON: nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  }
}

}  // namespace aerowrench
