#include "lcm_log_file.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <string>

using namespace aerowrench::cosim;

namespace {
// One LCM log event (big-endian framing) on `channel` with `data`.
std::string event(long number, const std::string& channel, const std::string& data) {
  std::string e;
  const auto u32 = [&](unsigned long v) {
    for (int s = 24; s >= 0; s -= 8) e += static_cast<char>((v >> s) & 0xff);
  };
  u32(0xEDA1DA01ul);
  u32(0);
  u32(static_cast<unsigned long>(number));
  u32(0);
  u32(0);
  u32(channel.size());
  u32(data.size());
  return e + channel + data;
}
}  // namespace

TEST(LcmLogFile, PathOfAWritingFileUrl) {
  EXPECT_EQ(*lcm_log_path("file:///tmp/x.lcmlog?mode=w"), "/tmp/x.lcmlog");
  EXPECT_EQ(*lcm_log_path("file://rel.lcmlog?speed=0&mode=a"), "rel.lcmlog");
  EXPECT_FALSE(lcm_log_path("file:///tmp/x.lcmlog"));  // LCM reads by default
  EXPECT_FALSE(lcm_log_path("file:///tmp/x.lcmlog?mode=r"));
  EXPECT_FALSE(lcm_log_path("udpm://239.255.76.67:7667"));
  EXPECT_FALSE(lcm_log_path("memq://"));
}

TEST(LcmLogFile, ATornOrShortLogIsAnErrorAndLosesOnlyItsTornEvent) {
  TempDir dir;
  const auto log = dir.path() / "run.lcmlog";
  LcmLogFile watched(log);
  const std::string first = event(0, "A", "0123456789"), second = event(1, "B", "abc");
  watched.published(1, 10);
  watched.published(1, 3);
  std::ofstream(log, std::ios::binary) << first << second;
  EXPECT_NO_THROW(watched.check_growth());
  EXPECT_NO_THROW(watched.check_closed());
  watched.published_other();  // an event that never reached the file
  EXPECT_THROW(watched.check_closed(), std::runtime_error);
  std::ofstream(log, std::ios::binary) << first << second.substr(0, 20);  // torn second event
  try {
    watched.check_closed();
    ADD_FAILURE() << "a torn log passed";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("it holds 1 of the 3 events published"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(std::filesystem::file_size(log), first.size());  // cut to its whole events
}

TEST(LcmLogFile, AFileThatStopsGrowingIsCaughtWhileRunning) {
  TempDir dir;
  const auto log = dir.path() / "run.lcmlog";
  LcmLogFile watched(log);
  std::ofstream(log, std::ios::binary) << event(0, "A", "x");
  for (int k = 0; k < 10000; ++k) watched.published(1, 20);  // 490 kB published, 30 B on disk
  EXPECT_THROW(watched.check_growth(), std::runtime_error);
}
