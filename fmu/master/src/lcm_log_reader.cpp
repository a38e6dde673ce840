#include "lcm_log_reader.hpp"

#include "csv_writer.hpp"

#include "aerowrench/fmi2/number_format.hpp"
#include "aerowrench_signals_t.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace aerowrench::cosim {

using fmi2::append_number;

namespace {

constexpr std::uint32_t kSyncWord = 0xEDA1DA01u;
constexpr size_t kEventHeaderBytes = 4 + 8 + 8 + 4 + 4;
// The smallest encoding of one signal: a name string of length 1 (i32 + NUL) and a double.
constexpr size_t kMinSignalBytes = 4 + 1 + 8;

std::uint64_t big_endian(const std::uint8_t* bytes, size_t count) {
  std::uint64_t value = 0;
  for (size_t i = 0; i < count; ++i) value = (value << 8) | bytes[i];
  return value;
}

// Reads the fields of an lcm-gen encoding front to back; every read is bounds-checked.
class Cursor {
 public:
  Cursor(const std::uint8_t* data, size_t size) : data_(data), size_(size) {}
  size_t left() const { return size_ - pos_; }
  bool i32(std::int32_t& out) { return read(out, 4); }
  bool i64(std::int64_t& out) { return read(out, 8); }
  // An LCM string: i32 length n (with the NUL) >= 1, then n bytes, the last one NUL.
  bool string() {
    std::int32_t length = 0;
    if (!i32(length) || length < 1 || static_cast<size_t>(length) > left()) return false;
    pos_ += static_cast<size_t>(length);
    return data_[pos_ - 1] == '\0';
  }
  bool skip(size_t count) {
    if (count > left()) return false;
    pos_ += count;
    return true;
  }

 private:
  template <typename T>
  bool read(T& out, size_t count) {
    if (count > left()) return false;
    out = static_cast<T>(big_endian(data_ + pos_, count));
    pos_ += count;
    return true;
  }
  const std::uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

// Why the payload (hash already checked) would not decode completely as an
// aerowrench.signals_t, or "" when it decodes: sim_time_s f64, component string,
// num_signals i32, name[num_signals] strings, value[num_signals] f64 (lcm-gen's order).
std::string signals_payload_error(const std::vector<std::uint8_t>& payload) {
  Cursor c(payload.data(), payload.size());
  std::int32_t num_signals = 0;
  if (!c.skip(8 + 8)) return "signals_t payload shorter than its hash and time";
  if (!c.string()) return "bad component string (length < 1, past the payload or no NUL)";
  if (!c.i32(num_signals)) return "signals_t payload ends before num_signals";
  if (num_signals < 0 || static_cast<size_t>(num_signals) > c.left() / kMinSignalBytes) {
    return "num_signals = " + std::to_string(num_signals) + " does not fit the " +
           std::to_string(c.left()) + " bytes left";
  }
  for (std::int32_t i = 0; i < num_signals; ++i) {
    if (!c.string()) {
      return "bad name string " + std::to_string(i) + " (length < 1, past the payload or no NUL)";
    }
  }
  if (!c.skip(8 * static_cast<size_t>(num_signals)))
    return "signals_t payload ends inside the values";
  return "";
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
struct MessageCleanup {
  void operator()(aerowrench_signals_t* m) const { aerowrench_signals_t_decode_cleanup(m); }
};

void add_message(const aerowrench_signals_t& msg, SignalTable& table,
                 std::map<std::string, size_t>& column_of) {
  if (table.rows.empty() || table.rows.back().time_s != msg.sim_time_s) {
    table.rows.push_back({msg.sim_time_s, {}});
  }
  for (std::int32_t i = 0; i < msg.num_signals; ++i) {
    const std::string name = std::string(msg.component) + "." + msg.name[i];
    const auto [it, added] = column_of.emplace(name, table.columns.size());
    if (added) table.columns.push_back(name);
    table.rows.back().values[it->second] = msg.value[i];
  }
  ++table.messages;
}

}  // namespace

void read_signals_log(const std::filesystem::path& log, const std::string& prefix,
                      SignalTable& table) {
  const std::string where = log.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(log, error)) {
    throw std::runtime_error("LCM log " + where + " is not a regular file");
  }
  const std::uintmax_t file_size = std::filesystem::file_size(log, error);
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(log.c_str(), "rb"));
  if (error || !file) throw std::runtime_error("cannot open LCM log " + where);

  std::map<std::string, size_t> column_of;
  for (size_t c = 0; c < table.columns.size(); ++c) column_of.emplace(table.columns[c], c);
  const std::int64_t signals_hash = __aerowrench_signals_t_get_hash();
  std::uint8_t header[kEventHeaderBytes];
  std::string channel;
  std::vector<std::uint8_t> payload;
  std::uintmax_t position = 0;  // bytes consumed so far
  long events = 0;              // events read whole
  const auto not_a_log = [&](const std::string& why) {
    throw std::runtime_error(where + " is not an LCM log (" + why + ")");
  };
  for (;;) {
    // Like liblcm, bytes before a sync word are skipped (and counted).
    std::uint32_t magic = 0;
    std::uintmax_t scanned = 0;
    int byte = 0;
    while ((byte = std::fgetc(file.get())) != EOF) {
      magic = (magic << 8) | static_cast<std::uint32_t>(byte);
      if (++scanned >= 4 && magic == kSyncWord) break;
    }
    if (byte == EOF) {
      table.skipped_bytes += scanned;
      if (events == 0 && file_size == 0) not_a_log("the file is empty");
      if (events == 0)
        not_a_log("no LCM sync word 0xEDA1DA01 in its " + std::to_string(file_size) +
                  " bytes: no event found");
      break;
    }
    table.skipped_bytes += scanned - 4;
    const std::uintmax_t offset = position + scanned - 4;
    bool framed = false;  // the event's header, channel and data are in the file
    const auto fail = [&](const std::string& cause) {
      if (events == 0 && offset > 0 && !framed) {
        not_a_log(
            "it does not begin with the LCM sync word 0xEDA1DA01, and the first one, at "
            "byte offset " +
            std::to_string(offset) + ", starts no valid event: " + cause);
      }
      throw std::runtime_error("LCM log " + where + ": event at byte offset " +
                               std::to_string(offset) + ": " + cause);
    };
    const std::uintmax_t left = offset < file_size ? file_size - offset : 0;
    if (left < kEventHeaderBytes) fail("truncated event header");
    if (std::fread(header + 4, 1, kEventHeaderBytes - 4, file.get()) != kEventHeaderBytes - 4) {
      fail("read error");
    }
    const auto channel_length = static_cast<std::int32_t>(big_endian(header + 20, 4));
    const auto data_length = static_cast<std::int32_t>(big_endian(header + 24, 4));
    if (channel_length < 1 || channel_length > kMaxLcmChannelLength) {
      fail("channel length " + std::to_string(channel_length) + " outside 1.." +
           std::to_string(kMaxLcmChannelLength));
    }
    if (static_cast<std::uintmax_t>(channel_length) > left - kEventHeaderBytes) {
      fail("channel beyond the end of the file");
    }
    const std::uintmax_t body_left =
        left - kEventHeaderBytes - static_cast<std::uintmax_t>(channel_length);
    if (data_length < 0 || static_cast<std::uintmax_t>(data_length) > body_left) {
      fail("data length " + std::to_string(data_length) + " beyond the end of the file");
    }
    channel.resize(static_cast<size_t>(channel_length));
    payload.resize(static_cast<size_t>(data_length));
    if (std::fread(channel.data(), 1, channel.size(), file.get()) != channel.size() ||
        std::fread(payload.data(), 1, payload.size(), file.get()) != payload.size()) {
      fail("read error");
    }
    framed = true;
    const bool ours = channel.compare(0, prefix.size(), prefix) == 0;
    if (!ours) {
      ++table.outside[channel];
    } else {
      std::int64_t hash = 0;
      Cursor c(payload.data(), payload.size());
      if (!c.i64(hash) || hash != signals_hash) {
        ++table.skipped;
        ++table.skipped_on[channel];
      } else if (const std::string cause = signals_payload_error(payload); !cause.empty()) {
        fail("channel " + channel + ": " + cause);
      } else {
        aerowrench_signals_t msg{};
        if (aerowrench_signals_t_decode(payload.data(), 0, data_length, &msg) < 0) {
          fail("channel " + channel + ": signals_t does not decode");
        }
        const std::unique_ptr<aerowrench_signals_t, MessageCleanup> cleanup(&msg);
        if (!std::isfinite(msg.sim_time_s))
          fail("channel " + channel + ": sim_time_s is not finite");
        add_message(msg, table, column_of);
      }
    }
    position = offset + kEventHeaderBytes + static_cast<std::uintmax_t>(channel_length) +
               static_cast<std::uintmax_t>(data_length);
    ++events;
  }
}

std::string signals_csv(const SignalTable& table) {
  std::string text = "time";
  for (const auto& name : table.columns) {
    text += ',';
    append_csv_field(text, name);
  }
  text += '\n';
  for (const SignalRow& row : table.rows) {
    append_number(text, row.time_s);
    for (size_t c = 0; c < table.columns.size(); ++c) {
      text += ',';
      if (const auto it = row.values.find(c); it != row.values.end())
        append_number(text, it->second);
    }
    text += '\n';
  }
  return text;
}

}  // namespace aerowrench::cosim
