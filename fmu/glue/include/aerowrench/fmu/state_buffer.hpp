// Byte buffers for FMU states (fmi2GetFMUstate / fmi2SerializeFMUstate): plain values appended
// in order, read back in the same order with bounds checks. A serialised state ends with
// state_checksum() of every byte before it (8 bytes, native byte order).
#pragma once

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace aerowrench::fmu {

// FNV-1a 64 (offset basis 14695981039346656037, prime 1099511628211): every step is a
// bijection of the running value, so any change of a single byte changes the result.
inline std::uint64_t state_checksum(const char* data, std::size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

inline constexpr std::size_t kStateChecksumSize = sizeof(std::uint64_t);

// The size of the state in front of its checksum; throws when the checksum does not match.
inline std::size_t checked_state_size(const char* data, std::size_t size) {
  std::uint64_t stored = 0;
  if (size < kStateChecksumSize) throw std::runtime_error("FMU state is truncated or corrupt");
  const std::size_t body = size - kStateChecksumSize;
  std::memcpy(&stored, data + body, kStateChecksumSize);
  if (stored != state_checksum(data, body)) {
    throw std::runtime_error("FMU state is corrupted: its checksum does not match its bytes");
  }
  return body;
}

class StateWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "plain values only");
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void put_string(const std::string& s) {
    put(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  void put_doubles(const std::vector<double>& v) {
    put(v.size());
    for (double x : v) put(x);
  }
  std::vector<char>& bytes() { return bytes_; }
  // Appends the checksum of everything written: the last put.
  void seal() { put(state_checksum(bytes_.data(), bytes_.size())); }

 private:
  std::vector<char> bytes_;
};

class StateReader {
 public:
  StateReader(const char* data, std::size_t size) : data_(data), size_(size) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>, "plain values only");
    need(sizeof(T));
    T value;
    std::memcpy(&value, data_ + pos_, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }
  std::string get_string() {
    const auto n = get<std::size_t>();
    need(n);
    std::string s(data_ + pos_, n);
    pos_ += n;
    return s;
  }
  std::vector<double> get_doubles() {
    const auto n = get<std::size_t>();
    need(n * sizeof(double));
    std::vector<double> v(n);
    for (auto& x : v) x = get<double>();
    return v;
  }
  bool at_end() const { return pos_ == size_; }

 private:
  void need(std::size_t n) const {
    if (n > size_ - pos_) throw std::runtime_error("FMU state is truncated or corrupt");
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace aerowrench::fmu
