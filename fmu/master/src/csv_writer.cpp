#include "csv_writer.hpp"

#include "aerowrench/fmi2/number_format.hpp"
#include "output_path.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aerowrench::cosim {

using fmi2::append_number;

void append_csv_field(std::string& line, const std::string& field) {
  if (field.find_first_of(",\"\r\n") == std::string::npos) {
    line += field;
    return;
  }
  line += '"';
  for (const char c : field) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : fd_(open_output_file(file, "CSV file")), path_(file), columns_(columns.size()) {
  buffer_.reserve(1 << 16);
  buffer_ = "time";
  for (const auto& c : columns) {
    buffer_ += ',';
    append_csv_field(buffer_, c);
  }
  buffer_ += '\n';
  pending_.push_back({buffer_.size(), std::nullopt});
  try {
    flush();
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

CsvWriter::~CsvWriter() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (const std::exception&) {
    // The file already holds every complete row that fit; the caller saw the error or is
    // unwinding from another one.
  }
  ::close(fd_);
}

void CsvWriter::write_row(double time, const double* values) {
  if (failed_)
    throw std::runtime_error("cannot write CSV file " + path_.string() +
                             ": an earlier write failed");
  append_number(buffer_, time);
  for (size_t i = 0; i < columns_; ++i) {
    buffer_ += ',';
    append_number(buffer_, values[i]);
  }
  buffer_ += '\n';
  pending_.push_back({buffer_.size(), time});
  const auto now = std::chrono::steady_clock::now();
  if (buffer_.size() > (1u << 15) || now - last_flush_ > std::chrono::milliseconds(100)) flush();
}

void CsvWriter::flush() {
  if (failed_ || fd_ < 0) return;
  std::string cause;
  const size_t written = write_fully(fd_, buffer_.data(), buffer_.size(), cause);
  if (written < buffer_.size()) {
    // Keep the rows that reached the disk whole and cut the torn one.
    size_t whole = 0;
    for (const PendingRow& row : pending_) {
      if (row.end > written) break;
      whole = row.end;
      if (row.time) last_time_on_disk_ = row.time;
    }
    const bool cut = ::ftruncate(fd_, bytes_on_disk_ + static_cast<long long>(whole)) == 0;
    fail(cut ? cause : cause + "; the last row may be incomplete");
  }
  bytes_on_disk_ += static_cast<long long>(written);
  for (const PendingRow& row : pending_) {
    if (row.time) last_time_on_disk_ = row.time;
  }
  buffer_.clear();
  pending_.clear();
  last_flush_ = std::chrono::steady_clock::now();
}

void CsvWriter::close() {
  if (fd_ < 0) return;
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(std::strerror(errno));
}

void CsvWriter::fail(const std::string& cause) {
  failed_ = true;
  std::string message = "cannot write CSV file " + path_.string() + ": " + cause + "; ";
  if (last_time_on_disk_) {
    message += "it holds the rows up to t = ";
    append_number(message, *last_time_on_disk_);
    message += " s";
  } else {
    message += "it holds no row";
  }
  throw std::runtime_error(message);
}

}  // namespace aerowrench::cosim
