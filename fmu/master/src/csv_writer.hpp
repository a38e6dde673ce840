// CSV results: a header `time,<component>.<variable>,...` and one row per communication
// point. Rows go to disk at least every 0.1 s of wall time, at close, and whenever the
// writer is destroyed (also when a run stops on an FMU error).
#pragma once

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace aerowrench::cosim {

class CsvWriter {
public:
  CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  // `values` has one entry per column given to the constructor.
  void write_row(double time, const double* values);
  void flush();

private:
  std::FILE* file_ = nullptr;
  std::filesystem::path path_;
  size_t columns_ = 0;
  std::string buffer_;
  std::chrono::steady_clock::time_point last_flush_;
};

}  // namespace aerowrench::cosim
