#include "csv_metadata.hpp"

#include "output_path.hpp"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

// A JSON string literal (RFC 8259): quotes, backslashes and control characters escaped.
std::string json_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned char>(c));
      out += escaped;
    } else {
      out += c;
    }
  }
  return out + '"';
}

// A CSVW column name: a URI template variable name, others characters percent-encoded.
std::string column_name(const std::string& title) {
  std::string out;
  for (const char c : title) {
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') {
      out += c;
    } else {
      char escaped[4];
      std::snprintf(escaped, sizeof escaped, "%%%02X", static_cast<unsigned char>(c));
      out += escaped;
    }
  }
  return out;
}

std::string datatype_json(const std::string& datatype) {
  if (datatype == "boolean") return R"({"base": "boolean", "format": "1|0"})";
  return json_string(datatype);
}

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& cause) {
  throw std::runtime_error("cannot write CSV metadata file " + file.string() + ": " + cause);
}

}  // namespace

std::filesystem::path csv_metadata_path(const std::filesystem::path& csv_file) {
  return std::filesystem::path(csv_file.string() + "-metadata.json");
}

CsvColumnInfo time_column_info() {
  CsvColumnInfo time;
  time.title = "time";
  time.unit = "s";
  time.description = "simulation time";
  return time;
}

std::string csv_metadata_json(const std::filesystem::path& csv_file,
                              const std::vector<CsvColumnInfo>& columns) {
  std::string json = "{\n  \"@context\": \"http://www.w3.org/ns/csvw\",\n  \"url\": " +
                     json_string(csv_file.filename().string()) +
                     ",\n  \"tableSchema\": {\n    \"columns\": [";
  for (size_t i = 0; i < columns.size(); ++i) {
    const CsvColumnInfo& c = columns[i];
    json += i == 0 ? "\n" : ",\n";
    json += "      {\"name\": " + json_string(column_name(c.title)) +
            ", \"titles\": " + json_string(c.title) +
            ", \"datatype\": " + datatype_json(c.datatype);
    if (!c.unit.empty()) json += ", \"schema:unitText\": " + json_string(c.unit);
    if (!c.causality.empty()) {
      json += ", " + json_string(kCausalityKey) + ": " + json_string(c.causality);
    }
    if (!c.description.empty()) json += ", \"dc:description\": " + json_string(c.description);
    json += "}";
  }
  return json + "\n    ]\n  }\n}\n";
}

void write_csv_metadata(const std::filesystem::path& csv_file,
                        const std::vector<CsvColumnInfo>& columns) {
  const std::filesystem::path file = csv_metadata_path(csv_file);
  const std::string text = csv_metadata_json(csv_file, columns);
  const int fd = open_output_file(file, "CSV metadata file");
  std::string cause;
  if (write_fully(fd, text.data(), text.size(), cause) < text.size()) {
    ::close(fd);
    fail(file, cause);
  }
  if (::close(fd) != 0) fail(file, std::strerror(errno));
}

}  // namespace aerowrench::cosim
