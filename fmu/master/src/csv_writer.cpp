#include "csv_writer.hpp"

#include "aerowrench/fmi2/number_format.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace aerowrench::cosim {

using fmi2::append_number;

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& columns)
    : path_(file), columns_(columns.size()) {
  file_ = std::fopen(file.c_str(), "w");
  if (file_ == nullptr) {
    throw std::runtime_error("cannot write " + file.string() + ": " + std::strerror(errno));
  }
  buffer_.reserve(1 << 16);
  buffer_ = "time";
  for (const auto& c : columns) {
    buffer_ += ',';
    buffer_ += c;
  }
  buffer_ += '\n';
  flush();
}

CsvWriter::~CsvWriter() {
  flush();
  std::fclose(file_);
}

void CsvWriter::write_row(double time, const double* values) {
  append_number(buffer_, time);
  for (size_t i = 0; i < columns_; ++i) {
    buffer_ += ',';
    append_number(buffer_, values[i]);
  }
  buffer_ += '\n';
  const auto now = std::chrono::steady_clock::now();
  if (buffer_.size() > (1u << 15) || now - last_flush_ > std::chrono::milliseconds(100)) flush();
}

void CsvWriter::flush() {
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    throw std::runtime_error("cannot write " + path_.string() + ": " + std::strerror(errno));
  }
  buffer_.clear();
  std::fflush(file_);
  last_flush_ = std::chrono::steady_clock::now();
}

}  // namespace aerowrench::cosim
