#include "lcm_log_reader.hpp"
#include "temp_dir.hpp"

#include "aerowrench_signals_t.h"
#include "error_text.hpp"

#include <gtest/gtest.h>
#include <lcm/eventlog.h>

#include <cstdint>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

using namespace aerowrench::cosim;

namespace {

using Bytes = std::string;

Bytes encode(double time, const char* component, std::vector<const char*> names,
             std::vector<double> values) {
  aerowrench_signals_t msg{};
  msg.sim_time_s = time;
  msg.component = const_cast<char*>(component);
  msg.num_signals = static_cast<std::int32_t>(names.size());
  msg.name = const_cast<char**>(names.data());
  msg.value = values.data();
  Bytes out(static_cast<size_t>(aerowrench_signals_t_encoded_size(&msg)), '\0');
  EXPECT_EQ(aerowrench_signals_t_encode(out.data(), 0, static_cast<int>(out.size()), &msg),
            static_cast<int>(out.size()));
  return out;
}

struct Event {
  std::string channel;
  Bytes data;
};

// Written by liblcm's own log writer: the framing is not ours.
void write_log(const std::filesystem::path& file, const std::vector<Event>& events) {
  lcm_eventlog_t* log = lcm_eventlog_create(file.c_str(), "w");
  ASSERT_NE(log, nullptr);
  for (const Event& e : events) {
    lcm_eventlog_event_t le{};
    le.timestamp = 1;
    le.channellen = static_cast<std::int32_t>(e.channel.size());
    le.datalen = static_cast<std::int32_t>(e.data.size());
    le.channel = const_cast<char*>(e.channel.data());
    le.data = const_cast<char*>(e.data.data());
    ASSERT_EQ(lcm_eventlog_write_event(log, &le), 0);
  }
  lcm_eventlog_destroy(log);
}

Bytes read_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), {});
}

void write_bytes(const std::filesystem::path& file, const Bytes& bytes) {
  std::ofstream(file, std::ios::binary) << bytes;
}

void put_be32(Bytes& b, size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + i] = static_cast<char>((v >> (24 - 8 * i)) & 0xFF);
}

std::string error_of(const std::filesystem::path& file, SignalTable& table) {
  return aerowrench::test::error_text<std::runtime_error>(
      [&] { read_signals_log(file, "AW_", table); });
}

// Event framing: 28-byte header (sync, eventnum, timestamp, channel length, data length).
constexpr size_t kHeader = 28;

}  // namespace

TEST(LcmLogReader, ConvertsSignalsMessagesToTheCsvTable) {
  TempDir dir;
  const auto log = dir.path() / "run.lcmlog";
  write_log(log, {{"AW_A", encode(0.0, "A", {"y", "x"}, {1.5, -2.0})},
                  {"AW_B", encode(0.0, "B", {"y"}, {0.25})},
                  {"OTHER_A", encode(9.0, "Z", {"q"}, {9.0})},
                  {"AW_A", encode(0.1, "A", {"y", "x"}, {3.0, 0.1})}});
  SignalTable table;
  read_signals_log(log, "AW_", table);
  EXPECT_EQ(table.messages, 3);
  EXPECT_EQ(table.skipped, 0);
  EXPECT_EQ(table.skipped_bytes, 0u);
  EXPECT_EQ(table.columns, (std::vector<std::string>{"A.y", "A.x", "B.y"}));
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0].time_s, 0.0);
  EXPECT_EQ(table.rows[1].time_s, 0.1);
  EXPECT_EQ(signals_csv(table), "time,A.y,A.x,B.y\n0,1.5,-2,0.25\n0.1,3,0.1,\n");
}

TEST(LcmLogReader, SkipsOtherTypesAndBytesBeforeASyncWord) {
  TempDir dir;
  const auto log = dir.path() / "run.lcmlog";
  write_log(log, {{"AW_X", Bytes(16, '\x7f')}, {"AW_A", encode(2.0, "A", {"y"}, {4.0})}});
  write_bytes(log, "junk" + read_bytes(log) + "tail");
  SignalTable table;
  read_signals_log(log, "AW_", table);
  EXPECT_EQ(table.skipped, 1);
  EXPECT_EQ(table.skipped_bytes, 8u);
  EXPECT_EQ(signals_csv(table), "time,A.y\n2,4\n");
}

TEST(LcmLogReader, NotARegularFileIsAnError) {
  SignalTable table;
  EXPECT_EQ(error_of("/dev/zero", table), "LCM log /dev/zero is not a regular file");
  EXPECT_EQ(error_of("/nonexistent.lcmlog", table),
            "LCM log /nonexistent.lcmlog is not a regular file");
}

// Each broken event comes after one good one: the error names the broken event's offset,
// and the good row stays in the table.
TEST(LcmLogReader, BadEventsAreErrorsNamingTheOffsetAndKeepEarlierRows) {
  TempDir dir;
  const auto log = dir.path() / "run.lcmlog";
  const Bytes good = encode(0.5, "A", {"y"}, {7.0});
  const Bytes bad_payload = encode(1.0, "A", {"y", "x"}, {1.0, 2.0});
  write_log(log, {{"AW_A", good}, {"AW_A", bad_payload}});
  const Bytes pristine = read_bytes(log);
  const size_t second = kHeader + 4 + good.size();  // offset of the second event
  const size_t payload = second + kHeader + 4;      // its payload: hash, time, component "A"
  const size_t num_signals = payload + 8 + 8 + 4 + 2;
  const size_t first_name = num_signals + 4;  // length of name[0] = "y"
  const std::string at =
      "LCM log " + log.string() + ": event at byte offset " + std::to_string(second) + ": ";

  const auto check = [&](const Bytes& bytes, const std::string& expected) {
    write_bytes(log, bytes);
    SignalTable table;
    EXPECT_EQ(error_of(log, table), at + expected);
    EXPECT_EQ(signals_csv(table), "time,A.y\n0.5,7\n");
  };
  Bytes b = pristine;
  put_be32(b, second + 24, 0x7fffffff);  // crash-lcm-datalen-overflow
  check(b, "data length 2147483647 beyond the end of the file");
  b = pristine;
  put_be32(b, second + 24, static_cast<std::uint32_t>(bad_payload.size() + 1));
  check(b, "data length " + std::to_string(bad_payload.size() + 1) + " beyond the end of the file");
  b = pristine;
  put_be32(b, second + 24, 0xffffffff);
  check(b, "data length -1 beyond the end of the file");
  b = pristine;
  put_be32(b, second + 20, 64);
  check(b, "channel length 64 outside 1..63");
  b = pristine;
  put_be32(b, second + 20, 0);
  check(b, "channel length 0 outside 1..63");
  check(pristine.substr(0, second + 27), "truncated event header");
  b = pristine;
  put_be32(b, num_signals, 0x10df6840);  // crash-lcm-oom-num-signals
  check(b, "channel AW_A: num_signals = 283076672 does not fit the 28 bytes left");
  b = pristine;
  put_be32(b, num_signals, 0xffffffff);
  check(b, "channel AW_A: num_signals = -1 does not fit the 28 bytes left");
  b = pristine;
  put_be32(b, num_signals, 3);  // 28 bytes left: 2 signals (26 bytes min) fit, 3 do not
  check(b, "channel AW_A: num_signals = 3 does not fit the 28 bytes left");
  b = pristine;
  put_be32(b, first_name, static_cast<std::uint32_t>(-1525));  // crash-lcm-negative-string-length
  check(b, "channel AW_A: bad name string 0 (length < 1, past the payload or no NUL)");
  b = pristine;
  put_be32(b, first_name, 0);
  check(b, "channel AW_A: bad name string 0 (length < 1, past the payload or no NUL)");
  b = pristine;
  b[first_name + 4 + 1] = 'z';  // crash-lcm-unterminated-name: "y" without its NUL
  check(b, "channel AW_A: bad name string 0 (length < 1, past the payload or no NUL)");
  b = pristine;
  put_be32(b, first_name, 1000);
  check(b, "channel AW_A: bad name string 0 (length < 1, past the payload or no NUL)");
  b = pristine;
  b[payload + 16 + 4 + 1] = 'B';  // component "A" without its NUL
  check(b, "channel AW_A: bad component string (length < 1, past the payload or no NUL)");
  b = pristine;
  put_be32(b, second + 24, static_cast<std::uint32_t>(bad_payload.size() - 1));  // values cut short
  check(b.substr(0, b.size() - 1), "channel AW_A: signals_t payload ends inside the values");
  b = pristine;
  put_be32(b, payload + 8, 0x7ff80000);  // sim_time_s = NaN
  put_be32(b, payload + 12, 0);
  check(b, "channel AW_A: sim_time_s is not finite");
}

TEST(LcmLogReader, CountsTheSkippedEventsPerChannel) {
  TempDir dir;
  const auto log = dir.path() / "run.lcmlog";
  write_log(log, {{"AW_X", Bytes(16, '\x7f')},
                  {"AW_A", encode(2.0, "A", {"y"}, {4.0})},
                  {"AW_X", Bytes(16, '\x7f')},
                  {"AW_Y", Bytes(4, '\x01')},
                  {"OTHER", encode(2.0, "A", {"y"}, {4.0})}});
  SignalTable table;
  read_signals_log(log, "AW_", table);
  EXPECT_EQ(table.skipped, 3);
  EXPECT_EQ(table.skipped_on, (std::map<std::string, long>{{"AW_X", 2}, {"AW_Y", 1}}));
  EXPECT_EQ(table.outside, (std::map<std::string, long>{{"OTHER", 1}}));
  EXPECT_EQ(table.messages, 1);
}

TEST(LcmLogReader, AFileWithoutEventsOrNotBeginningWithOneIsNotAnLcmLog) {
  TempDir dir;
  const auto file = dir.path() / "x";
  const std::string not_a_log = file.string() + " is not an LCM log (";
  SignalTable table;
  write_bytes(file, "");
  EXPECT_EQ(error_of(file, table), not_a_log + "the file is empty)");
  write_bytes(file, "time,A.y\n0,1\n");
  EXPECT_EQ(error_of(file, table),
            not_a_log + "no LCM sync word 0xEDA1DA01 in its 13 bytes: no event found)");
  // A sync word by chance inside other data, starting no valid event.
  write_bytes(file, "\x89PNG\r\n\x1a\n\xed\xa1\xda\x01" + Bytes(30, '\xff'));
  EXPECT_EQ(error_of(file, table),
            not_a_log +
                "it does not begin with the LCM sync word 0xEDA1DA01, and the first one, at byte "
                "offset 8, starts no valid event: channel length -1 outside 1..63)");
  EXPECT_TRUE(table.rows.empty());
}
