// Reader of an LCM log of aerowrench.signals_t messages (aerowrench-lcm2csv): the table of
// the CSV aerowrench-cosim writes, `time,<component>.<name>,...`, one row per sim time.
// The log is read untrusted: the event framing (LCM log format: sync word 0xEDA1DA01,
// event number i64, timestamp i64, channel length i32, data length i32, channel, data;
// big-endian) and every signals_t payload are checked before anything is allocated from
// them, so a corrupt log is an error, never a crash or an allocation of its claimed sizes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace aerowrench::cosim {

inline constexpr int kMaxLcmChannelLength = 63;  // LCM's limit on a channel name

struct SignalRow {
  double time_s = 0.0;
  std::map<size_t, double> values;  // column -> value; a column missing here is an empty cell
};

struct SignalTable {
  std::vector<std::string> columns;  // <component>.<name>, in order of first appearance
  std::vector<SignalRow> rows;
  long messages = 0;                       // signals_t messages read
  long skipped = 0;                        // events on <prefix>* channels holding another LCM type
  std::uintmax_t skipped_bytes = 0;        // bytes outside events (before a sync word, trailing)
  std::map<std::string, long> skipped_on;  // <prefix>* channel -> its events of another type
  std::map<std::string, long> outside;     // channel not under <prefix> -> its events
};

// Adds the signals_t messages on channels <prefix><component> (other types are skipped) to
// `table`; consecutive messages with one sim time fill one row. Bytes before a sync word
// are skipped as liblcm does (counted in skipped_bytes). Throws std::runtime_error
// naming the file and the byte offset of the first bad event (truncated header, channel length
// outside 1..63, data beyond the end of the file, a signals_t payload that does not decode
// or has a non-finite time); `table` then holds everything read before that event. A file
// with no event (empty, or no sync word in it), or that does not begin with a sync word and
// whose first event is bad, is not an LCM log: the error says so, naming the file.
void read_signals_log(const std::filesystem::path& log, const std::string& prefix,
                      SignalTable& table);

// The CSV text of `table`: header, then one line per row (shortest round-trip numbers).
std::string signals_csv(const SignalTable& table);

}  // namespace aerowrench::cosim
