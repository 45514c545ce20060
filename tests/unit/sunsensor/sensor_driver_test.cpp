// ADCS2 attitude-sensor drivers (drivers/gyro/analog_gyro, drivers/sunsensor/sun_panels)
// against the host_sim device models as the independent oracle: GyroModel voltage law
// (V = 1.35 V + 15 mV/(°/s) ω) and SimAdc quantisation (16 bit, 3.3 V), photodiode
// transimpedance 15 kΩ and temperature sensor 0.5 V + 10 mV/°C (sim_board.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/gyro/analog_gyro.hpp"
#include "drivers/sunsensor/sun_panels.hpp"
#include "host_sim/devices/gyro_model.hpp"
#include "host_sim/devices/sim_adc.hpp"

namespace {

using namespace adcs;

constexpr double kLsbV = 3.3 / 65535.0;                       // [V] one count
constexpr double kLsbRate = kLsbV / (0.015 * 180.0 / M_PI);    // [rad/s] one count of the gyro

struct FakePin final : hal::GpioPin {
  bool v = false;
  void write(bool high) override { v = high; }
  bool read() const override { return v; }
};

TEST(AnalogGyroDriver, RecoversTruthRateThroughTheDeviceModelWithinOneCount) {
  sim::GyroParams gp;
  gp.white_sigma_rad_s = 0.0;  // noise-free device for the conversion check
  sim::GyroModel gyro(gp, sim::Rng(1));
  sim::SimAdc adc(16, 3.3, 0.0, sim::Rng(2));
  for (int a = 0; a < 3; ++a) adc.connect(std::uint8_t(a), [&gyro, a]() { return gyro.sample_voltage(a, 0.0); });
  drivers::AnalogGyro drv(&adc, drivers::AnalogGyroConfig{});
  const math::Vec3d cases[] = {{0, 0, 0}, {0.02, -0.02, 0.02}, {0.5, -1.0, 1.1}, {-1.1, 0.3, -0.7}};
  for (const auto& w : cases) {
    gyro.set_truth(w);
    const auto s = drv.read(1000, NAN);
    ASSERT_TRUE(s.valid);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.value.omega_B[i], w[i], 0.6 * kLsbRate + 1e-6) << i;
  }
  // Beyond ±67 °/s the device clamps at the range: the driver reports the axis invalid.
  gyro.set_truth(math::Vec3d(0, 0, 1.3));
  const auto sat = drv.read(2000, NAN);
  EXPECT_FALSE(sat.valid);
  EXPECT_EQ(sat.value.axis_valid, 0x3);
  EXPECT_EQ(drv.faults().range, 1u);
}

TEST(AnalogGyroDriver, TemperatureCompensationRemovesNullDriftAndSensitivityChange) {
  drivers::AnalogGyroConfig c;
  c.null_drift_V_per_K[0] = 2e-3f;     // 2 mV/K = 0.13 °/s per K uncompensated
  c.sensitivity_tc_per_K[0] = -1e-3f;  // −0.1 %/K
  const drivers::AnalogGyro drv(nullptr, c);
  const double w = 0.3, T = -15.0, dT = T - 25.0;
  const double v = 1.35 + 2e-3 * dT + 0.85944 * (1.0 - 1e-3 * dT) * w;  // the calibration law
  EXPECT_NEAR(drv.rate_from_voltage(0, float(v), float(T)), w, 2e-6);
  // Uncompensated (NaN temperature): −0.08 V / 0.859 V/(rad/s) = −0.093 rad/s of null drift,
  // +4 % of 0.3 rad/s = +0.012 rad/s of sensitivity change: 0.081 rad/s off.
  EXPECT_NEAR(std::fabs(drv.rate_from_voltage(0, float(v), NAN) - w), 0.0811, 0.001);
}

TEST(AnalogGyroDriver, MountingAxisMapNotFittedAndOpenChannel) {
  sim::SimAdc adc(16, 3.3, 0.0, sim::Rng(2));
  adc.connect(0, []() { return 1.35 + 0.85944 * 0.1; });
  adc.connect(1, []() { return 1.35 - 0.85944 * 0.2; });
  adc.connect(2, []() { return 0.0; });  // output shorted to ground
  drivers::AnalogGyroConfig c;
  c.axis[0] = 1; c.axis[1] = 0; c.sign[1] = -1;
  drivers::AnalogGyro drv(&adc, c);
  const auto s = drv.read(5, NAN);
  EXPECT_FALSE(s.valid);
  EXPECT_EQ(s.value.axis_valid, 0x3);
  EXPECT_NEAR(s.value.omega_B[0], -0.2, 1e-3);
  EXPECT_NEAR(s.value.omega_B[1], -0.1, 1e-3);
  EXPECT_EQ(drv.faults().rail, 1u);
  drivers::AnalogGyro none(nullptr, drivers::AnalogGyroConfig{});
  EXPECT_FALSE(none.read(5, 20.0f).valid);
}

TEST(SunPanelsDriver, CurrentsTemperaturesSaturationAndEnableLines) {
  sim::SimAdc adc(16, 3.3, 0.0, sim::Rng(3));
  const double i_A[6] = {170e-6, 0.0, 85e-6, 1.7e-6, 120e-6, 300e-6};  // last: 4.5 V → rail
  for (int f = 0; f < 6; ++f) {
    adc.connect(std::uint8_t(3 + f), [i = i_A[f]]() { return i * 15e3; });
    adc.connect(std::uint8_t(21 + f), [f]() { return 0.5 + 0.01 * (-10.0 + 10.0 * f); });
  }
  FakePin pins[6];
  drivers::SunPanelsConfig c;
  for (int f = 0; f < 6; ++f) c.enable[f] = &pins[f];
  drivers::SunPanels drv(&adc, c);
  drv.enable(0x3F);
  for (const auto& p : pins) EXPECT_TRUE(p.v);
  const auto s = drv.read(7);
  EXPECT_FALSE(s.valid);  // face 5 saturated
  EXPECT_EQ(s.value.saturated_mask, 0x20);
  EXPECT_EQ(s.value.valid_mask, 0x1F);
  for (int f = 0; f < 5; ++f) {
    EXPECT_NEAR(s.value.i_A[f], i_A[f], kLsbV / 15e3) << f;            // one count = 3.4 nA
    EXPECT_NEAR(s.value.t_C[f], -10.0 + 10.0 * f, kLsbV / 0.01) << f;  // one count = 5 mK
  }
  drv.enable(0x1E);  // faces 0 and 5 off
  EXPECT_FALSE(pins[0].v);
  EXPECT_FALSE(pins[5].v);
  const auto d = drv.read(8);
  EXPECT_EQ(d.value.valid_mask, 0x1E);
  EXPECT_TRUE(std::isnan(d.value.t_C[0]));
}

}  // namespace
