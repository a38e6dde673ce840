// Reading and parsing of the project's JSON files (designs, configs): a bounded regular file,
// and a nesting limit (nlohmann's recursive copy and dump overflow the stack on inputs nested
// tens of thousands deep).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

namespace aerowrench {

constexpr int kMaxJsonDepth = 64;
constexpr std::uintmax_t kMaxJsonFileBytes = 16u << 20;

// The text of the `kind` file (e.g. "design", "config") at `path`. Throws Error naming the
// path when it cannot be opened or read, is not a regular file (/dev/zero or a FIFO would be
// read forever) or is larger than 16 MiB.
template <class Error>
std::string read_json_file_text(const std::string& path, const std::string& kind) {
  std::error_code error;
  if (std::filesystem::exists(std::filesystem::status(path, error))) {  // else: cannot open
    if (!std::filesystem::is_regular_file(path, error)) throw Error(path + ": not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > kMaxJsonFileBytes) {
      throw Error(path + ": larger than 16 MiB, not a " + kind + " file");
    }
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the " + kind + " file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": read error");
  return text.str();
}

// Throws Error (constructible from a message) naming `source` for invalid or too deeply nested
// JSON, numbers beyond double's range included.
template <class Error>
nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  const auto limit = [&source](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth)
      throw Error(source + ": not valid JSON: nested deeper than " + std::to_string(kMaxJsonDepth) +
                  " levels");
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const nlohmann::json::exception& e) {
    throw Error(source + ": not valid JSON: " + e.what());
  }
}

}  // namespace aerowrench
