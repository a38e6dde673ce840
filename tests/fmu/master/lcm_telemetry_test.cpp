#include "lcm_telemetry.hpp"

#include "aerowrench_signals_t.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace aerowrench::cosim;

namespace {

struct Received {
  std::vector<std::string> channels;
  std::vector<double> times;
  std::vector<std::string> components;
  std::vector<std::vector<std::string>> names;
  std::vector<std::vector<double>> values;
};

void on_signals(const lcm_recv_buf_t*, const char* channel, const aerowrench_signals_t* msg,
                void* user) {
  auto* r = static_cast<Received*>(user);
  r->channels.push_back(channel);
  r->times.push_back(msg->sim_time_s);
  r->components.push_back(msg->component);
  r->names.emplace_back(msg->name, msg->name + msg->num_signals);
  r->values.emplace_back(msg->value, msg->value + msg->num_signals);
}

}  // namespace

// memq:// delivers in-process: publish one row, receive one message per component.
TEST(LcmTelemetry, PublishesOneSignalsMessagePerComponentOverMemq) {
  LcmTelemetry telemetry(
      "memq://", "AW_",
      {{"plant", {"p_W[1]", "p_W[3]"}, {0, 2}}, {"ctrl", {"thrust_cmd[1]"}, {1}}});
  Received received;
  aerowrench_signals_t_subscription_t* subscription =
      aerowrench_signals_t_subscribe(telemetry.handle(), "AW_.*", on_signals, &received);
  const double row[] = {1.5, 7.25, -0.125};
  telemetry.publish(0.042, row);
  while (lcm_handle_timeout(telemetry.handle(), 0) > 0) {
  }
  aerowrench_signals_t_unsubscribe(telemetry.handle(), subscription);
  ASSERT_EQ(received.channels.size(), 2u);
  EXPECT_EQ(received.channels[0], "AW_plant");
  EXPECT_EQ(received.channels[1], "AW_ctrl");
  EXPECT_EQ(received.times[0], 0.042);
  EXPECT_EQ(received.components[0], "plant");
  EXPECT_EQ(received.names[0], (std::vector<std::string>{"p_W[1]", "p_W[3]"}));
  EXPECT_EQ(received.values[0], (std::vector<double>{1.5, -0.125}));
  EXPECT_EQ(received.values[1], (std::vector<double>{7.25}));
}

TEST(LcmTelemetry, BadUrlIsReported) {
  EXPECT_THROW(LcmTelemetry("nosuchprovider://x", "AW_", {}), std::runtime_error);
}
