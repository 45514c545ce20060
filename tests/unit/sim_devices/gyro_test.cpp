// Gyro model: configured noise statistics over 10^5 samples (mean and σ within 5 %), ARW
// per-sample conversion, rate random walk growth, saturation, voltage and ADC path.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/devices/gyro_model.hpp"
#include "host_sim/devices/sim_adc.hpp"
#include "stats.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;
using test::kSamples;
using test::Stats;

TEST(Gyro, WhiteNoiseAndBiasStatistics) {
  GyroParams p;
  p.bias_rad_s = Vec3d(0.01, -0.02, 0.005);
  GyroModel g(p, Rng(5));
  const Vec3d w(0.05, -0.1, 0.2);
  g.set_truth(w);
  const double sigma = math::deg2rad(0.2);  // seed 001 §4.6.3
  for (int axis = 0; axis < 3; ++axis) {
    Stats s;
    for (int k = 0; k < kSamples; ++k) s.add(g.sample_rate(axis, 0.1 * k) - w[axis]);
    EXPECT_NEAR(s.mean(), p.bias_rad_s[axis], 0.05 * sigma) << axis;
    EXPECT_NEAR(s.stddev(), sigma, 0.05 * sigma) << axis;
  }
}

TEST(Gyro, AngleRandomWalkScalesWithSampleTime) {
  GyroParams p;
  p.white_sigma_rad_s = 0.0;
  p.arw_rad_sqrt_s = math::deg2rad(2.0) / 60.0;  // 2 °/√h (seed 000 Table 4) in rad/√s
  GyroModel g(p, Rng(9));
  const double dt = 0.02;
  Stats s;
  for (int k = 0; k < kSamples; ++k) s.add(g.sample_rate(0, dt * k));
  const double sigma = p.arw_rad_sqrt_s / std::sqrt(dt);  // seed 000 §3.10: scaled by T_s^−0.5
  EXPECT_NEAR(s.mean(), 0.0, 0.05 * sigma);
  EXPECT_NEAR(s.stddev(), sigma, 0.05 * sigma);
}

TEST(Gyro, RateRandomWalkVarianceGrowsLinearly) {
  GyroParams p;
  p.white_sigma_rad_s = 0.0;
  p.rrw_rad_s_sqrt_s = 1e-4;
  // Many independent gyros (seeds), bias after N samples at Δt: σ_β = RRW √(N Δt).
  Stats s;
  const int n = 100;
  const double dt = 0.1;
  for (int run = 0; run < 4000; ++run) {
    GyroModel g(p, Rng(1000 + run));
    for (int k = 1; k <= n; ++k) (void)g.sample_rate(0, dt * k);
    s.add(g.bias(0));
  }
  const double expect = 1e-4 * std::sqrt(n * dt);  // first sample uses nominal Δt = 0.1 s too
  EXPECT_NEAR(s.stddev(), expect, 0.05 * expect);
}

TEST(Gyro, SaturationVoltageAndAdc) {
  GyroParams p;
  p.white_sigma_rad_s = 0.0;
  GyroModel g(p, Rng(1));
  g.set_truth(Vec3d(math::deg2rad(100.0), math::deg2rad(-10.0), 0.0));
  EXPECT_DOUBLE_EQ(g.sample_rate(0, 0.0), math::deg2rad(67.0));  // ±67 °/s range
  EXPECT_NEAR(g.sample_voltage(1, 0.0), 1.35 - 0.15, 1e-12);      // 15 mV/°/s
  SimAdc adc(16, 3.3, 0.0, Rng(1));
  adc.connect(0, [&]() { return g.sample_voltage(1, 0.0); });
  std::uint16_t c = 0;
  ASSERT_EQ(adc.read(0, c), Status::Ok);
  EXPECT_EQ(c, static_cast<std::uint16_t>(std::nearbyint(1.2 / 3.3 * 65535.0)));
  EXPECT_EQ(adc.read(1, c), Status::InvalidArgument);
  EXPECT_EQ(adc.resolution_bits(), 16);
  EXPECT_EQ(adc.reference_uV(), 3300000U);
}

TEST(Gyro, SameSeedSameStream) {
  GyroParams p;
  p.rrw_rad_s_sqrt_s = 1e-4;
  GyroModel a(p, Rng(77)), b(p, Rng(77));
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(a.sample_rate(k % 3, 0.01 * k), b.sample_rate(k % 3, 0.01 * k));
}

}  // namespace
}  // namespace adcs::sim
