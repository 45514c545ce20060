// Output scaling (seed 001 Eq. 7.12, Eq. 4.7, Tables 3.8/3.10, §3.4.3, §7.3, Table H.2).
// Expected values are recomputed here in double from the seed's table entries.
#include <gtest/gtest.h>

#include <cmath>

#include "control/bdot/scaling.hpp"

namespace adcs::control::bdot {
namespace {

constexpr double kAlpha = 3.93e-3;
const double kR293Air = (1.25 / 0.01578) / (1 + kAlpha * (358.15 - 293.0));  // Table 3.8
double r_air(double t_C) { return kR293Air * (1 + kAlpha * (t_C + 273.15 - 293.0)); }  // Eq. 4.7
const double kNA = 250 * 0.075 * 0.075;  // n_w A [m²], Table 3.8
int duty_of(double v) { return static_cast<int>(std::lround(5000 + 1000 * v)); }  // (V + 5)·10 %

TEST(Scaling, ResistanceReproducesTable38MaxCurrent) {
  const auto c = ScalingConfig<float>::seed();
  EXPECT_NEAR(1.25 / coil_resistance<float>(c.air, 85.0f), 15.78e-3, 1e-6);  // Table 3.8
  const auto q = ScalingConfig<QB>::seed();
  EXPECT_NEAR(1.25 / coil_resistance<QB>(q.air, QB::from_int(85)).to_double(), 15.78e-3, 1e-6);
  // Colder coil, lower resistance (the reason for Table 7.1's faster detumble at −25 °C).
  EXPECT_NEAR(coil_resistance<float>(c.air, -25.0f), r_air(-25.0), 1e-3);
  EXPECT_LT(coil_resistance<float>(c.air, -25.0f), coil_resistance<float>(c.air, 30.0f));
}

TEST(Scaling, SeedDutyAtDefault30C) {
  const auto c = ScalingConfig<float>::seed();
  const CoilCommand cmd = scale<float>({0.01f, -0.005f, 0.0f}, c);
  const double vx = 0.01 * r_air(30.0) / kNA, vy = -0.005 * r_air(30.0) / kNA;  // Eq. 7.12
  EXPECT_EQ(cmd.duty_per_10k[0], duty_of(vx));
  EXPECT_EQ(cmd.duty_per_10k[1], duty_of(vy));
  EXPECT_EQ(cmd.duty_per_10k[2], 5000);
  EXPECT_EQ(cmd.voltage_mV[0], std::lround(vx * 1000));
  EXPECT_FALSE(cmd.temp_measured);
  EXPECT_EQ(cmd.driver_enable_mask, 0x007);  // Table H.2 defaults: drivers 1..3
  EXPECT_EQ(cmd.saturated_axes, 0);
}

TEST(Scaling, SaturatesAt125V_Duty375To625) {
  const auto c = ScalingConfig<QB>::seed();
  using D = Num<QB>::Dipole;
  const CoilCommand cmd = scale<QB>({D::from_double(1.0), D::from_double(-1.0), D::from_double(0.02)}, c);
  EXPECT_EQ(cmd.duty_per_10k[0], 6250);
  EXPECT_EQ(cmd.duty_per_10k[1], 3750);
  EXPECT_EQ(cmd.saturated_axes, 0b011);
  EXPECT_EQ(cmd.voltage_mV[0], 1250);
  EXPECT_EQ(cmd.duty_per_10k[2], duty_of(0.02 * r_air(30.0) / kNA));
}

TEST(Scaling, MeasuredTemperatureUsed) {
  const auto c = ScalingConfig<float>::seed();
  const CoilCommand cmd = scale<float>({0.01f, 0, 0}, c, Stamped<float>{85.0f, 0, true});
  EXPECT_TRUE(cmd.temp_measured);
  EXPECT_EQ(cmd.duty_per_10k[0], duty_of(0.01 * r_air(85.0) / kNA));
}

TEST(Scaling, TwoCoilsPerAxisShareTheDipole) {
  auto c = ScalingConfig<float>::seed();
  c.driver_enable_mask = 0x03F;  // drivers 1..6: both air-core sets
  const CoilCommand cmd = scale<float>({0.01f, 0.01f, 0.01f}, c);
  EXPECT_EQ(cmd.duty_per_10k[0], duty_of(0.5 * 0.01 * r_air(30.0) / kNA));
  c.driver_enable_mask = driver_bit(1) | driver_bit(5);  // x from set A, y from set B, no z
  const CoilCommand c2 = scale<float>({0.01f, 0.01f, 0.01f}, c);
  EXPECT_EQ(c2.duty_per_10k[1], duty_of(0.01 * r_air(30.0) / kNA));
  EXPECT_EQ(c2.dead_axes, 0b100);
  EXPECT_EQ(c2.duty_per_10k[2], 5000);
}

TEST(Scaling, IronCoreSetAndDeadAxes) {
  auto c = ScalingConfig<float>::seed();
  c.set = CoilSet::kIronCore;
  const CoilCommand dead = scale<float>({0.01f, 0.01f, 0.01f}, c);  // default mask has no 7..9
  EXPECT_EQ(dead.driver_enable_mask, 0);
  EXPECT_EQ(dead.dead_axes, 0b111);
  EXPECT_EQ(dead.duty_per_10k[0], 5000);
  c.driver_enable_mask = 0x1FF;
  const CoilCommand cmd = scale<float>({0.01f, 0.0f, 0.0f}, c);
  EXPECT_EQ(cmd.driver_enable_mask, 0x1C0);
  const double r_wire = 200 * M_PI * 0.010 * 1.68e-8 / (M_PI * 0.065e-3 * 0.065e-3);
  const double r = r_wire * (1 + kAlpha * (30 + 273.15 - 293)) + 62.5;  // Table 3.10 resistor
  EXPECT_EQ(cmd.duty_per_10k[0], duty_of(0.01 * r / (1000 * 200 * M_PI * 0.005 * 0.005)));
  EXPECT_EQ(cmd.on_per_10k, 2700);  // Table 3.10: 27 % on-time
  EXPECT_EQ(cmd.on_time_us, 27000U);
}

TEST(Scaling, MeasurementWindowTable38) {
  const CoilCommand cmd = scale<QB>({}, ScalingConfig<QB>::seed());
  EXPECT_EQ(cmd.period_us, 100000U);
  EXPECT_EQ(cmd.on_per_10k, 8800);        // Table 3.8: 88 % on-time
  EXPECT_EQ(cmd.on_time_us, 88000U);
  EXPECT_EQ(cmd.measure_start_us, 89000U);  // after a 1 ms discharge
  EXPECT_EQ(cmd.measure_window_us, 11000U);
  // Table 3.8: 99 % discharge in 0.33481 ms at 85 °C (its R) -> τ_85 = 0.33481 ms / ln 100.
  // τ = L/R grows as R falls: at −40 °C the 1 ms wait must still leave < 0.1 % of the current.
  const double alpha = 3.93e-3;
  const double tau85_us = 334.81 / std::log(100.0);
  const double tau_m40_us = tau85_us * (1 + alpha * (358.15 - 293)) / (1 + alpha * (233.15 - 293));
  const double settle_us = static_cast<double>(cmd.measure_start_us - cmd.on_time_us);
  EXPECT_LT(std::exp(-settle_us / tau_m40_us), 1e-3);
  EXPECT_GT(std::exp(-334.81 / (tau85_us * (1 + alpha * (358.15 - 293)) / (1 + alpha * (248.15 - 293)))), 0.04)
      << "the seed's 0.335 ms leaves > 4 % at -25 degC (why we wait longer)";
}

TEST(Scaling, FixedMatchesFloatWithinOneCount) {
  const auto cf = ScalingConfig<float>::seed();
  const auto cq = ScalingConfig<QB>::seed();
  using D = Num<QB>::Dipole;
  for (double m = -0.03; m <= 0.03; m += 0.0000731) {
    for (double t_C : {-25.0, 30.0, 85.0}) {
      const D mq = D::from_double(m);
      const float mf = static_cast<float>(mq.to_double());
      const auto a = scale<float>({mf, mf, mf}, cf, Stamped<float>{static_cast<float>(t_C), 0, true});
      const auto b = scale<QB>({mq, mq, mq}, cq, Stamped<QB>{QB::from_double(t_C), 0, true});
      ASSERT_LE(std::abs(a.duty_per_10k[0] - b.duty_per_10k[0]), 1) << m << " " << t_C;
      const double v = std::fabs(m) * r_air(t_C) / kNA;
      ASSERT_LE(std::abs(a.duty_per_10k[0] - duty_of(std::min(v, 1.25) * (m < 0 ? -1 : 1))), 1);
    }
  }
}

}  // namespace
}  // namespace adcs::control::bdot
