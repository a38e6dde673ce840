// The W3C CSV on the Web (CSVW) metadata of a CSV result: `<file>.csv-metadata.json` beside
// `<file>.csv` (the CSVW naming convention), one column description per CSV column in header
// order: `titles` the header text, `name` the same with every character other than a letter,
// digit, `_` or `.` percent-encoded (CSVW names are URI template variables), `datatype`,
// and, when known, the unit as `schema:unitText` (CSVW has no unit property of its own; the
// schema.org prefix is in its default context), the description as `dc:description` and the
// FMU causality under the aerowrench key kCausalityKey. The CSV header itself stays plain
// names, so readers that know nothing of CSVW are unaffected.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::cosim {

inline constexpr const char* kCausalityKey = "https://github.com/aerowrench/cosim#causality";

struct CsvColumnInfo {
  std::string title;                // as in the CSV header
  std::string datatype = "double";  // a CSVW built-in: double, integer, boolean (written 0/1)
  std::string unit, causality, description;  // "" = not written
};

// `<file>.csv` -> `<file>.csv-metadata.json`.
std::filesystem::path csv_metadata_path(const std::filesystem::path& csv_file);

// The metadata document of `csv_file` (its `url` is the CSV's file name).
std::string csv_metadata_json(const std::filesystem::path& csv_file,
                              const std::vector<CsvColumnInfo>& columns);

// Writes csv_metadata_json to csv_metadata_path (open_output_file; every write checked).
// Throws std::runtime_error naming the metadata file and the cause.
void write_csv_metadata(const std::filesystem::path& csv_file,
                        const std::vector<CsvColumnInfo>& columns);

// The time column's description: `time`, double, in s.
CsvColumnInfo time_column_info();

}  // namespace aerowrench::cosim
