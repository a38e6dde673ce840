#include "aerowrench/drone/drone_state_telemetry.hpp"

#include "aerowrench_drone_state_t.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

using namespace aerowrench::drone;

namespace {

void on_state(const lcm_recv_buf_t*, const char*, const aerowrench_drone_state_t* msg, void* user) {
  auto** out = static_cast<aerowrench_drone_state_t**>(user);
  if (*out) aerowrench_drone_state_t_destroy(*out);
  *out = aerowrench_drone_state_t_copy(msg);
}

}  // namespace

TEST(DroneStateTelemetry, MapsContractVariablesIntoTheMessage) {
  // A plant with 6 rotors and a controller; each variable's value encodes its name.
  std::map<std::string, double> values;
  for (int i = 1; i <= 3; ++i) {
    values["plant/true_p_W[" + std::to_string(i) + "]"] = 10 + i;
    values["plant/true_v_W[" + std::to_string(i) + "]"] = 20 + i;
    values["plant/true_omega_B[" + std::to_string(i) + "]"] = 30 + i;
    values["plant/body_force_B[" + std::to_string(i) + "]"] = 40 + i;
    values["plant/body_torque_B[" + std::to_string(i) + "]"] = 50 + i;
    values["plant/ft_force_B[" + std::to_string(i) + "]"] = 60 + i;
    values["controller/ref_p_W[" + std::to_string(i) + "]"] = 70 + i;
  }
  for (int i = 1; i <= 4; ++i) values["plant/true_q_WB[" + std::to_string(i) + "]"] = 0.1 * i;
  for (int i = 1; i <= 6; ++i) values["controller/wrench_cmd[" + std::to_string(i) + "]"] = 80 + i;
  for (int i = 1; i <= 12; ++i) {
    values["plant/thrust[" + std::to_string(i) + "]"] = 100 + i;
    values["controller/thrust_cmd[" + std::to_string(i) + "]"] = 200 + i;
  }
  values["plant/rotor_count"] = 6;
  const auto sources =
      drone_state_sources([&](const std::string& role, const std::string& name) -> const double* {
        const auto it = values.find(role + "/" + name);
        return it == values.end() ? nullptr : &it->second;
      });
  lcm_t* lcm = lcm_create("memq://");
  ASSERT_NE(lcm, nullptr);
  aerowrench_drone_state_t* received = nullptr;
  aerowrench_drone_state_t_subscription_t* subscription =
      aerowrench_drone_state_t_subscribe(lcm, "AW_DRONE_STATE", on_state, &received);
  DroneStateTelemetry telemetry(lcm, "AW_DRONE_STATE", sources);
  telemetry.publish(2.5);
  while (lcm_handle_timeout(lcm, 0) > 0) {
  }
  ASSERT_NE(received, nullptr);
  const aerowrench_drone_state_t& got = *received;
  EXPECT_EQ(got.sim_time_s, 2.5);
  EXPECT_EQ(got.p_W[2], 13);
  EXPECT_EQ(got.v_W[0], 21);
  EXPECT_EQ(got.omega_B[1], 32);
  EXPECT_DOUBLE_EQ(got.q_WB[3], 0.4);
  ASSERT_EQ(got.num_rotors, 6);
  EXPECT_EQ(got.thrust_N[5], 106);
  EXPECT_EQ(got.thrust_cmd_N[0], 201);
  EXPECT_EQ(got.wrench_body_B[3], 51);
  EXPECT_EQ(got.wrench_sensor_B[2], 63);
  EXPECT_EQ(got.wrench_sensor_B[4], 0);  // ft_torque_B absent: zero
  EXPECT_EQ(got.wrench_cmd_B[5], 86);
  EXPECT_EQ(got.p_ref_W[0], 71);
  EXPECT_EQ(got.q_ref_WB[0], 0);  // ref_q_WB absent: zero
  // Values are read at publish time, not when the sources are made.
  values["plant/true_p_W[1]"] = -1.0;
  telemetry.publish(2.6);
  while (lcm_handle_timeout(lcm, 0) > 0) {
  }
  EXPECT_EQ(received->p_W[0], -1.0);
  aerowrench_drone_state_t_destroy(received);
  aerowrench_drone_state_t_unsubscribe(lcm, subscription);
  lcm_destroy(lcm);
}
