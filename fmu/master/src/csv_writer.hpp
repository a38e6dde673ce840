// CSV results: a header `time,<component>.<variable>,...` (RFC 4180: a name holding a comma,
// a double quote or a line break is quoted) and one row per communication point. Rows go to
// disk at least every 0.1 s of wall time and at close(). Every write is checked: when one
// fails (a full disk), the file is cut back to its last complete row and the error names the
// file and the time of that row; the writer then accepts nothing more.
#pragma once

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace aerowrench::cosim {

// Appends `field` to `line` as one RFC 4180 field.
void append_csv_field(std::string& line, const std::string& field);

class CsvWriter {
 public:
  // Opens with open_output_file (check_output_path is the caller's job) and writes the header.
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);
  // Writes what it can without throwing (a failed run still keeps its complete rows).
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // `values` has one entry per column given to the constructor.
  void write_row(double time, const double* values);
  void flush();
  // Flushes and closes; throws std::runtime_error naming the file when that fails.
  void close();
  // The time of the last row on disk (nullopt: none yet).
  std::optional<double> last_time_on_disk() const { return last_time_on_disk_; }

 private:
  void fail(const std::string& cause);

  int fd_ = -1;
  std::filesystem::path path_;
  size_t columns_ = 0;
  std::string buffer_;
  struct PendingRow {
    size_t end;                  // offset in buffer_ just past the row's '\n'
    std::optional<double> time;  // nullopt: the header
  };
  std::vector<PendingRow> pending_;
  long long bytes_on_disk_ = 0;
  std::optional<double> last_time_on_disk_;
  bool failed_ = false;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace aerowrench::cosim
