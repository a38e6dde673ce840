// Random generator, measurement noise and F/T sensor.
#include "aerowrench/plant/ft_sensor.hpp"
#include "aerowrench/plant/measurement_noise.hpp"
#include "aerowrench/plant/plant.hpp"
#include "aerowrench/plant/random.hpp"
#include "plant_test_support.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <vector>

namespace aerowrench {
namespace {

struct SampleStats {
  double mean = 0.0;
  double sigma = 0.0;
};

SampleStats stats(const std::vector<double>& x) {
  SampleStats s;
  for (double v : x) s.mean += v;
  s.mean /= x.size();
  for (double v : x) s.sigma += (v - s.mean) * (v - s.mean);
  s.sigma = std::sqrt(s.sigma / (x.size() - 1));
  return s;
}

TEST(GaussianRandom, StandardNormalMoments) {
  GaussianRandom random(42);
  std::vector<double> x(200000);
  double fourth = 0.0;
  int within_one_sigma = 0;
  for (double& v : x) {
    v = random.normal();
    fourth += v * v * v * v;
    within_one_sigma += std::abs(v) < 1.0;
  }
  const SampleStats s = stats(x);
  EXPECT_LT(std::abs(s.mean), 0.01);         // 4.5 standard errors
  EXPECT_NEAR(s.sigma, 1.0, 0.01);           // 6.3 standard errors of the sample sigma
  EXPECT_NEAR(fourth / x.size(), 3.0, 0.1);  // kurtosis of a normal, 4.6 standard errors
  EXPECT_NEAR(within_one_sigma / double(x.size()), std::erf(1.0 / std::sqrt(2.0)), 0.005);
}

TEST(GaussianRandom, SeededAndResumable) {
  GaussianRandom a(7), b(7), c(8);
  EXPECT_EQ(a.next_u64(), b.next_u64());
  EXPECT_NE(a.next_u64(), c.next_u64());
  b.next_u64();
  const RandomState saved = a.state();
  const double next = a.normal();
  a.normal();
  a.set_state(saved);
  EXPECT_EQ(a.normal(), next);
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    ASSERT_GT(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(MeasurementNoise, SampleSigmaPerChannel) {
  // Tognon tech. report Sec. B.
  const NoiseParams params{0.01, 0.02, 3.0 * M_PI / 180.0, 0.1};
  const MeasurementNoise noise(params);
  GaussianRandom random(3);
  RigidBodyState truth;
  truth.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  truth.v_W = Eigen::Vector3d(-1.0, 0.5, 0.0);
  truth.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  truth.omega_B = Eigen::Vector3d(0.3, -0.2, 0.1);
  const int samples = 40000;
  std::vector<std::vector<double>> channel(12, std::vector<double>(samples));
  for (int k = 0; k < samples; ++k) {
    const RigidBodyState m = noise.measure(truth, random);
    const Eigen::AngleAxisd delta(truth.q_WB.conjugate() * m.q_WB);  // body-frame error
    const Eigen::Vector3d delta_B = delta.angle() * delta.axis();
    for (int i = 0; i < 3; ++i) {
      channel[i][k] = m.p_W[i] - truth.p_W[i];
      channel[3 + i][k] = m.v_W[i] - truth.v_W[i];
      channel[6 + i][k] = delta_B[i];
      channel[9 + i][k] = m.omega_B[i] - truth.omega_B[i];
    }
    ASSERT_NEAR(m.q_WB.norm(), 1.0, 1e-12);
  }
  const double sigma[4] = {params.position_sigma_m, params.velocity_sigma_mps,
                           params.attitude_sigma_rad, params.angular_velocity_sigma_radps};
  for (int c = 0; c < 12; ++c) {
    const SampleStats s = stats(channel[c]);
    const double expected = sigma[c / 3];
    EXPECT_NEAR(s.sigma, expected, 0.02 * expected) << "channel " << c;  // 5.7 standard errors
    EXPECT_LT(std::abs(s.mean), 5.0 * expected / std::sqrt(samples)) << "channel " << c;
  }
}

TEST(MeasurementNoise, ZeroSigmaIsTheTruthAndDrawsNothing) {
  const MeasurementNoise noise(NoiseParams{});
  GaussianRandom random(5);
  const RandomState before = random.state();
  RigidBodyState truth;
  truth.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  truth.q_WB = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
  const RigidBodyState m = noise.measure(truth, random);
  EXPECT_EQ(m.p_W, truth.p_W);
  EXPECT_EQ(m.v_W, truth.v_W);
  EXPECT_EQ(m.q_WB.coeffs(), truth.q_WB.coeffs());
  EXPECT_EQ(m.omega_B, truth.omega_B);
  EXPECT_EQ(random.state().s, before.s);
}

TEST(FtSensor, FirstOrderFilterStepResponse) {
  const double h = 1e-3, tau = 0.01;
  FtSensor sensor(FtSensorParams{0.0, 0.0, tau}, h);
  GaussianRandom random(1);
  for (int k = 1; k <= 100; ++k) {
    sensor.update(Eigen::Vector3d(10.0, 0.0, -5.0), Eigen::Vector3d(0.0, 2.0, 0.0), random);
    const double response = 1.0 - std::exp(-k * h / tau);
    EXPECT_NEAR(sensor.force_B_N().x(), 10.0 * response, 1e-12);
    EXPECT_NEAR(sensor.force_B_N().z(), -5.0 * response, 1e-12);
    EXPECT_NEAR(sensor.torque_B_Nm().y(), 2.0 * response, 1e-12);
  }
  FtSensor unfiltered(FtSensorParams{}, h);
  unfiltered.update(Eigen::Vector3d(1.0, 2.0, 3.0), Eigen::Vector3d(4.0, 5.0, 6.0), random);
  EXPECT_EQ(unfiltered.force_B_N(), Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_EQ(unfiltered.torque_B_Nm(), Eigen::Vector3d(4.0, 5.0, 6.0));
}

TEST(FtSensor, NoiseSigma) {
  FtSensor sensor(FtSensorParams{0.5, 0.05, 0.0}, 1e-3);
  GaussianRandom random(9);
  const int samples = 40000;
  std::vector<double> fx(samples), tz(samples);
  for (int k = 0; k < samples; ++k) {
    sensor.update(Eigen::Vector3d(45.0, 0.0, 0.0), Eigen::Vector3d::Zero(), random);
    fx[k] = sensor.force_B_N().x() - 45.0;
    tz[k] = sensor.torque_B_Nm().z();
  }
  EXPECT_NEAR(stats(fx).sigma, 0.5, 0.01);
  EXPECT_NEAR(stats(tz).sigma, 0.05, 0.001);
}

TEST(MeasurementNoise, PlantNoiseHasTheConfiguredSigma) {
  const Design design = test::reference_design("tognon_n7_paper");
  PlantParams params;
  params.wall.enabled = false;
  params.noise = NoiseParams{0.01, 0.02, 3.0 * M_PI / 180.0, 0.1};
  params.initial.thrust_N = test::exact_hover_thrust(design);
  params.seed = 2024;
  Plant plant(design, params);
  const int samples = 10000;
  std::vector<double> px(samples), vy(samples), rz(samples), wx(samples);
  for (int k = 1; k <= samples; ++k) {
    ASSERT_EQ(plant.advance_to(k * 1e-3), PlantStatus::ok);
    const PlantOutputs& out = plant.outputs();
    const Eigen::AngleAxisd delta(out.truth.q_WB.conjugate() * out.measured.q_WB);
    px[k - 1] = out.measured.p_W.x() - out.truth.p_W.x();
    vy[k - 1] = out.measured.v_W.y() - out.truth.v_W.y();
    rz[k - 1] = (delta.angle() * delta.axis()).z();
    wx[k - 1] = out.measured.omega_B.x() - out.truth.omega_B.x();
  }
  EXPECT_NEAR(stats(px).sigma, 0.01, 0.04 * 0.01);  // 5.6 standard errors
  EXPECT_NEAR(stats(vy).sigma, 0.02, 0.04 * 0.02);
  EXPECT_NEAR(stats(rz).sigma, 3.0 * M_PI / 180.0, 0.04 * 3.0 * M_PI / 180.0);
  EXPECT_NEAR(stats(wx).sigma, 0.1, 0.04 * 0.1);
}

TEST(MeasurementNoise, PlantWithoutNoiseMeasuresTheTruth) {
  const Design design = test::reference_design("tognon_n7_paper");
  PlantParams params;
  params.wall.enabled = false;
  params.initial.omega_B = Eigen::Vector3d(0.1, -0.2, 0.3);
  Plant plant(design, params);
  ASSERT_EQ(plant.advance_to(0.5), PlantStatus::ok);
  const PlantOutputs& out = plant.outputs();
  EXPECT_EQ(out.measured.p_W, out.truth.p_W);
  EXPECT_EQ(out.measured.v_W, out.truth.v_W);
  EXPECT_EQ(out.measured.q_WB.coeffs(), out.truth.q_WB.coeffs());
  EXPECT_EQ(out.measured.omega_B, out.truth.omega_B);
}

}  // namespace
}  // namespace aerowrench
