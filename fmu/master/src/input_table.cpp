#include "input_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace aerowrench::cosim {
namespace {

// The RFC 4180 fields of one line (a quoted field may hold commas and doubled quotes).
std::vector<std::string> fields_of(const std::string& line, const std::string& where) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      fields.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  if (quoted) throw std::runtime_error(where + ": a quoted field does not end");
  return fields;
}

double number_of(const std::string& field, const std::string& where) {
  const size_t begin = field.find_first_not_of(" \t");
  const size_t end = field.find_last_not_of(" \t");
  const std::string text = begin == std::string::npos ? "" : field.substr(begin, end - begin + 1);
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  char* stop = nullptr;
  const double value = std::strtod(text.c_str(), &stop);
  if (text.empty() || *stop != '\0' || !std::isfinite(value)) {
    throw std::runtime_error(where + ": '" + text + "' is not a finite number");
  }
  return value;
}

}  // namespace

InputTable read_input_table(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot open the input file " + file.string());
  InputTable table;
  table.file = file;
  std::string line;
  long number = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    const std::string where = file.string() + " line " + std::to_string(number);
    std::vector<std::string> fields = fields_of(line, where);
    if (!header) {
      if (fields.front() != "time") {
        throw std::runtime_error(where + ": the first column must be 'time', not '" +
                                 fields.front() + "'");
      }
      table.columns.assign(fields.begin() + 1, fields.end());
      header = true;
      continue;
    }
    if (fields.size() != table.columns.size() + 1) {
      throw std::runtime_error(where + ": " + std::to_string(fields.size()) +
                               " fields, the header has " +
                               std::to_string(table.columns.size() + 1));
    }
    const double time = number_of(fields.front(), where + ", time");
    if (!table.times.empty() && time < table.times.back()) {
      throw std::runtime_error(where + ": time " + fields.front() +
                               " is before the previous row's; times must not decrease");
    }
    table.times.push_back(time);
    std::vector<double>& row = table.values.emplace_back();
    for (size_t c = 1; c < fields.size(); ++c) {
      row.push_back(number_of(fields[c], where + ", column '" + table.columns[c - 1] + "'"));
    }
  }
  if (in.bad()) throw std::runtime_error("cannot read the input file " + file.string());
  if (!header) throw std::runtime_error(file.string() + ": no header line");
  if (table.times.empty()) throw std::runtime_error(file.string() + ": no rows after the header");
  return table;
}

double table_value(const InputTable& table, size_t column, double time, bool interpolate) {
  const double tolerance = 1e-12 * std::max(1.0, std::fabs(time));
  // The first row after `time`; the row before it is the last at or before `time`.
  const auto after = std::upper_bound(table.times.begin(), table.times.end(), time + tolerance);
  if (after == table.times.begin()) return table.values.front()[column];
  const size_t at = static_cast<size_t>(after - table.times.begin()) - 1;
  if (after == table.times.end() || !interpolate) return table.values[at][column];
  const double t0 = table.times[at], t1 = table.times[at + 1];
  const double y0 = table.values[at][column], y1 = table.values[at + 1][column];
  const double s = std::clamp((time - t0) / (t1 - t0), 0.0, 1.0);
  return y0 + s * (y1 - y0);
}

}  // namespace aerowrench::cosim
