// Input values over time from a CSV file (--input-file): a header whose first column is
// `time`, then one column per input; one row per time point, times non-decreasing (a time
// given twice is a step: from it on the later row applies).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::cosim {

struct InputTable {
  std::filesystem::path file;
  std::vector<std::string> columns;         // the header after `time`
  std::vector<double> times;                // one per row
  std::vector<std::vector<double>> values;  // values[row][column]
};

// Throws std::runtime_error naming the file (and the line, for a row that is not numbers, has
// another number of fields than the header, or goes back in time).
InputTable read_input_table(const std::filesystem::path& file);

// Column `column` at `time`: linear between the rows around it when `interpolate`, else the
// value of the last row at or before it; before the first row the first row's value, after
// the last the last's. A row time within 1e-12 (relative) of `time` counts as at it.
double table_value(const InputTable& table, size_t column, double time, bool interpolate);

}  // namespace aerowrench::cosim
