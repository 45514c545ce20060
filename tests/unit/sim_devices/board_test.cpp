// SimBoard end to end through the HAL objects: magnetometer read over I2C with the coil field
// in and after the actuation window, arbitration between two boards, ADC channel map,
// determinism of the whole board (same seed -> identical byte streams).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "host_sim/devices/coil_field.hpp"
#include "host_sim/devices/sim_board.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;

DeviceTruth truth_at(double t) {
  DeviceTruth d;
  d.t_s = t;
  d.b_B = Vec3d(20e-6 * std::cos(0.01 * t), -15e-6, 30e-6 * std::sin(0.01 * t));
  d.omega_BN_B = Vec3d(0.01, -0.02, 0.03);
  d.sHat_B = Vec3d(1, 0.5, -0.3).normalized();
  d.illumination = 1.0;
  d.sun_irradiance = 1361.0;
  d.albedo_B = Vec3d(0, 0, -300);
  return d;
}

// Post-mag on magnetometer i; returns counts.
bool read_mag(SimBoard& b, int i, TimeUs t_us, std::int16_t out[3]) {
  b.set_time_us(t_us);
  const std::uint8_t cmd = hmc6343::kPostMag;
  if (b.i2c().write(kMagAddr7[i], &cmd, 1) != Status::Ok) return false;
  b.set_time_us(t_us + 1000);
  std::uint8_t rx[6];
  if (b.i2c().read(kMagAddr7[i], rx, 6) != Status::Ok) return false;
  for (int k = 0; k < 3; ++k) out[k] = hmc6343::be16(rx + 2 * k);
  return true;
}

std::vector<std::uint16_t> run_stream(std::uint64_t seed) {
  SimActuators act;
  SimBoard b(default_board_config(2, seed), act);
  std::vector<std::uint16_t> s;
  for (int k = 0; k < 200; ++k) {
    const TimeUs t = 100000ULL * k;
    b.set_time_us(t);
    b.update_truth(truth_at(1e-6 * static_cast<double>(t)));
    std::int16_t m[3];
    EXPECT_TRUE(read_mag(b, k % 2, t + 90000, m));
    for (int i = 0; i < 3; ++i) s.push_back(static_cast<std::uint16_t>(m[i]));
    for (std::uint8_t ch = 0; ch <= kAdcCoilTemp; ++ch) {
      std::uint16_t c = 0;
      EXPECT_EQ(b.adc().read(ch, c), Status::Ok) << int(ch);
      s.push_back(c);
    }
  }
  return s;
}

TEST(SimBoard, SameSeedGivesIdenticalStreams) {
  const auto a = run_stream(2024), b = run_stream(2024), c = run_stream(2025);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(SimBoard, MagnetometerSeesCoilsOnlyDuringActuation) {
  SimActuators act;
  SimBoardConfig cfg = default_board_config(2, 1);
  for (auto& m : cfg.mag) m.noise_angle_rad = 0.0;
  SimBoard b(cfg, act);
  DeviceTruth d = truth_at(0.0);
  b.update_truth(d);
  // Permanent magnet + Earth only.
  const Vec3d pm = dipole_field(cfg.magnet_dipole_B, cfg.mag[0].position_B - cfg.magnet_position_B);
  std::int16_t m[3];
  ASSERT_TRUE(read_mag(b, 0, 0, m));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(m[i] * 1e-7, d.b_B[i] + pm[i], 0.051e-6) << i;
  // ADCS2 drives x coils at +1.25 V for 88 ms.
  b.set_time_us(100000);
  b.arbitration().write(true);
  ASSERT_EQ(b.coil_pwm(0, 0).set_duty(6250), Status::Ok);
  b.driver_enable(1).write(true);
  b.driver_enable(4).write(true);
  std::int16_t on[3], after[3];
  ASSERT_TRUE(read_mag(b, 0, 150000, on));
  b.set_time_us(188000);
  b.driver_enable(1).write(false);
  b.driver_enable(4).write(false);
  ASSERT_TRUE(read_mag(b, 0, 188000 + 1000, after));  // 1 ms into the measurement window
  double d_on = 0, d_after = 0;
  for (int i = 0; i < 3; ++i) {
    d_on = std::max(d_on, std::abs(on[i] - m[i]) * 1e-7);
    d_after = std::max(d_after, std::abs(after[i] - m[i]) * 1e-7);
  }
  EXPECT_GT(d_on, 5e-6);     // tens of µT while the coils are on
  EXPECT_LT(d_after, 0.2e-6);  // ≤ 1 count + Earth-field change after 1 ms of discharge
  const ActuatorOutput o = act.evaluate(0.2);
  EXPECT_EQ(o.controlling_board, 2);
  EXPECT_GT(o.dipole_B.x(), 0.0);
}

TEST(SimBoard, Adcs1CannotTakeTheLineAndHasNoAttitudeSensors) {
  SimActuators act;
  SimBoard b1(default_board_config(1, 3), act), b2(default_board_config(2, 4), act);
  b1.arbitration().write(true);  // ignored: ADCS1 only senses the line
  EXPECT_FALSE(b1.arbitration().read());
  b2.arbitration().write(true);
  EXPECT_TRUE(b1.arbitration().read());
  std::uint16_t c = 0;
  EXPECT_EQ(b1.adc().read(kAdcGyro, c), Status::InvalidArgument);
  EXPECT_EQ(b2.adc().read(kAdcGyro, c), Status::Ok);
  EXPECT_EQ(b1.eeprom().page_size(), 64U);
  EXPECT_EQ(b1.flash().size(), 2U * 1024U * 1024U);
  EXPECT_THROW(b1.driver_enable(10), std::out_of_range);
}

TEST(SimBoard, AdcChannelMapScaling) {
  SimActuators act;
  SimBoardConfig cfg = default_board_config(2, 5);
  cfg.afe.adc_noise_counts = 0.0;
  cfg.gyro.white_sigma_rad_s = 0.0;
  SimBoard b(cfg, act);
  DeviceTruth d = truth_at(0.0);
  d.omega_BN_B = Vec3d(math::deg2rad(10.0), 0, 0);
  b.update_truth(d);
  std::uint16_t c = 0;
  ASSERT_EQ(b.adc().read(kAdcGyro, c), Status::Ok);
  EXPECT_EQ(c, static_cast<std::uint16_t>(std::nearbyint((1.35 + 0.15) / 3.3 * 65535.0)));
  ASSERT_EQ(b.adc().read(kAdcCoilTemp, c), Status::Ok);  // 30 °C -> 0.8 V
  EXPECT_EQ(c, static_cast<std::uint16_t>(std::nearbyint(0.8 / 3.3 * 65535.0)));
  EXPECT_EQ(b.adc().read(kAdcCoilTemp + 1, c), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::sim
