#include "aerowrench/fmu/resource_uri.hpp"

#include <cctype>
#include <stdexcept>

namespace aerowrench::fmu {

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decode(const std::string& s, const std::string& uri) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) {
      throw std::invalid_argument("resource URI '" + uri + "': truncated percent-encoding");
    }
    const int a = hex_value(s[i + 1]);
    const int b = hex_value(s[i + 2]);
    if (a < 0 || b < 0 || (a == 0 && b == 0)) {
      throw std::invalid_argument("resource URI '" + uri + "': bad percent-encoding '" +
                                  s.substr(i, 3) + "'");
    }
    out += static_cast<char>(a * 16 + b);
    i += 2;
  }
  return out;
}

bool starts_with_ci(const std::string& s, const char* prefix) {
  for (size_t i = 0; prefix[i] != '\0'; ++i) {
    if (i >= s.size() ||
        std::tolower(static_cast<unsigned char>(s[i])) != static_cast<unsigned char>(prefix[i])) {
      return false;
    }
  }
  return true;
}

}  // namespace

std::string resource_directory(const char* uri_text) {
  if (uri_text == nullptr || *uri_text == '\0') {
    throw std::invalid_argument("fmuResourceLocation is empty; the FMU needs its resources/");
  }
  const std::string uri = uri_text;
  if (!starts_with_ci(uri, "file:")) {
    throw std::invalid_argument("resource URI '" + uri + "': only the file: scheme is supported");
  }
  std::string rest = uri.substr(5);
  if (rest.rfind("//", 0) == 0) {
    const size_t slash = rest.find('/', 2);
    const std::string authority = rest.substr(2, slash == std::string::npos ? slash : slash - 2);
    if (!authority.empty() && !(authority.size() == 9 && starts_with_ci(authority, "localhost"))) {
      throw std::invalid_argument("resource URI '" + uri + "': host '" + authority +
                                  "' is not local");
    }
    rest = slash == std::string::npos ? std::string() : rest.substr(slash);
  }
  if (rest.empty() || rest[0] != '/') {
    throw std::invalid_argument("resource URI '" + uri + "': the path must be absolute");
  }
  if (rest.find_first_of("?#") != std::string::npos) {
    throw std::invalid_argument("resource URI '" + uri + "': query or fragment not allowed");
  }
  std::string path = percent_decode(rest, uri);
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

}  // namespace aerowrench::fmu
