// Byte buffers for FMU states (fmi2GetFMUstate / fmi2SerializeFMUstate): plain values appended
// in order, read back in the same order with bounds checks.
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace aerowrench::fmu {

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
