// SimActuators: coil power vs hand calculation from seed 001 Tables 3.8 / 3.10 and the
// Table 7.1 driver figure, period-average dipole, measurement-window discharge, arbitration.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/devices/coil_field.hpp"
#include "host_sim/devices/sim_actuators.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;

constexpr double kT = 0.1;          // [s] control period (10 Hz, seed 001 §7)
constexpr double kOnAir = 0.088;    // [s] 88 % on-time (Table 3.8)
constexpr double kOnIron = 0.027;   // [s] 27 % on-time (Table 3.10)
constexpr std::uint16_t kDutyMax = 6250;  // 62.5 % = +1.25 V (§7.3)

// One period: duty on `coils`, enables on at t0 and off at t0 + on.
void run_period(SimActuators& a, int board, std::initializer_list<int> drivers, std::uint16_t duty,
                double t0, double on) {
  for (int d : drivers) {
    a.command_duty(board, d - 1, duty, t0);
    a.command_enable(board, d, true, t0);
    a.command_enable(board, d, false, t0 + on);
  }
}

TEST(Actuators, AirCoilPowerMatchesTable38At85C) {
  SimActuators a;
  a.set_all_coil_temperatures_C(85.0);
  run_period(a, 1, {1, 2, 3, 4, 5, 6}, kDutyMax, 0.0, kOnAir);
  const ActuatorOutput o = a.evaluate(kT);
  // Table 3.8: max power per coil 17.4 mW = (1.25 V)² / 79.21 Ω × 0.88 (L/R transients < 0.2 %).
  const double hand = 1.25 * 1.25 / (1.25 / 0.01578) * 0.88;
  for (int k = 0; k < 6; ++k) {
    EXPECT_NEAR(o.coil_power_W[k], hand, 0.002 * hand) << k;
    EXPECT_NEAR(o.coil_power_W[k], 17.4e-3, 0.1e-3) << k;  // table rounds 17.36
    EXPECT_NEAR(o.on_fraction[k], 0.88, 1e-9);
  }
  // Table 7.1 caption: the six drivers consume ≈ 26.4 mW = 6 × 5 mW × 0.88.
  EXPECT_NEAR(o.driver_power_total_W, 26.4e-3, 1e-9);
  // Table 3.8's 134.2 mW total counts the drivers at 5 mW continuously: 6 × (17.36 + 5).
  EXPECT_NEAR(o.coil_power_total_W + 6 * 5e-3, 134.2e-3, 0.3e-3);
  for (int k = 6; k < 9; ++k) EXPECT_EQ(o.coil_power_W[k], 0.0);
}

TEST(Actuators, IronCoilPowerMatchesTable310) {
  ActuatorConfig c = seed_actuator_config();
  for (int k = 6; k < 9; ++k) c.coils[k].r293_ohm = 0.0;  // Table 3.10 counts the 62.5 Ω only
  SimActuators a(c);
  run_period(a, 1, {7, 8, 9}, kDutyMax, 0.0, kOnIron);
  const ActuatorOutput o = a.evaluate(kT);
  for (int k = 6; k < 9; ++k) {
    // L/R of the iron core (5.7 ms) is not negligible against 27 ms: hand calculation of the
    // exact first-order response, P = R/T ∫ i², versus the table's steady-state 6.75 mW.
    const double r = 62.5, tau = c.coils[k].inductance_H / r, i_ss = 1.25 / r;
    const double e_on = std::exp(-kOnIron / tau);
    const double i_off = i_ss * (1 - e_on);
    const double int_on = i_ss * i_ss * (kOnIron - 2 * tau * (1 - e_on) + 0.5 * tau * (1 - e_on * e_on));
    const double e_off = std::exp(-(kT - kOnIron) / tau);
    const double int_off = i_off * i_off * 0.5 * tau * (1 - e_off * e_off);
    EXPECT_NEAR(o.coil_power_W[k], r * (int_on + int_off) / kT, 1e-9) << k;
    EXPECT_NEAR(1.25 / r, 20.0e-3, 1e-12);                        // Table 3.10 max current
    EXPECT_NEAR(1.25 * 1.25 / r * 0.27, 6.75e-3, 1e-9);           // Table 3.10 per coil
    EXPECT_LT(o.coil_power_W[k], 6.75e-3);
  }
  // Table 3.10 total 35.3 mW = 3 × (6.75 + 5) mW (drivers continuous).
  EXPECT_NEAR(3 * (1.25 * 1.25 / 62.5 * 0.27 + 5e-3), 35.3e-3, 0.1e-3);
}

TEST(Actuators, PeriodAverageDipoleOfAirCoils) {
  SimActuators a;  // 30 °C
  const std::uint16_t duty = 5800;  // +0.8 V
  run_period(a, 1, {1, 4}, duty, 0.0, kOnAir);  // both x coils
  const ActuatorOutput o = a.evaluate(kT);
  const double r30 = coil_resistance(a.config().coils[0], 30.0);
  const double tau = a.config().coils[0].inductance_H / r30;
  // on-time average: i_ss (t_on − τ (1 − e^{−t_on/τ})) plus the decay tail i_ss τ: ≈ i_ss t_on.
  const double i_ss = 0.8 / r30;
  const double expect_avg = i_ss * (kOnAir - tau * (1 - std::exp(-kOnAir / tau)) + tau * (1 - std::exp(-kOnAir / tau))) / kT;
  EXPECT_NEAR(o.current_avg_A[0], expect_avg, 1e-9 * i_ss);
  const double m_hand = 2 * 250 * 0.075 * 0.075 * i_ss * 0.88;
  EXPECT_NEAR(o.dipole_B.x(), m_hand, 1e-6 * m_hand);
  EXPECT_NEAR(o.dipole_B.y(), 0.0, 1e-15);
  EXPECT_NEAR(o.dipole_B.z(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(o.t_start_s, 0.0);
  EXPECT_DOUBLE_EQ(o.t_end_s, kT);
}

TEST(Actuators, NegativeDutyGivesNegativeDipoleAndSharedAxisPwm) {
  SimActuators a;
  // Duty written for coil (x, set A) only: with the seed's shared axis PWM, set B follows.
  a.command_duty(1, coil_index(0, 0), 3750, 0.0);  // −1.25 V
  a.command_enable(1, 4, true, 0.0);               // only driver 4 (x, set B) enabled
  const ActuatorOutput o = a.evaluate(kT);
  EXPECT_LT(o.dipole_B.x(), 0.0);
  EXPECT_NEAR(o.current_end_A[3], -1.25 / coil_resistance(a.config().coils[3], 30.0), 1e-9);
  EXPECT_EQ(o.current_end_A[0], 0.0);
}

TEST(Actuators, MeasurementWindowDischarge) {
  SimActuators a;
  a.set_all_coil_temperatures_C(85.0);
  const int pt = a.register_field_point(Vec3d(0.015, 0.0, 0.0));  // 30 mm inside the x coil
  run_period(a, 1, {1}, kDutyMax, 0.0, kOnAir);
  const Vec3d b_on = a.coil_field_at_magnetometer_B(0.08, pt);
  const Vec3d b_99 = a.coil_field_at_magnetometer_B(kOnAir + 0.33481e-3, pt);
  const Vec3d b_end = a.coil_field_at_magnetometer_B(kOnAir + 2e-3, pt);
  // On axis at 30 mm: Eq. 3.14 for one 250-turn coil at 15.78 mA.
  EXPECT_NEAR(b_on.norm(), eq314_on_axis_field(250, 15.78e-3, 0.075, 0.03), 1e-3 * b_on.norm());
  EXPECT_NEAR(b_99.norm() / b_on.norm(), 0.01, 1e-5);
  EXPECT_LT(b_end.norm(), 1e-10);  // < 0.1 nT 2 ms into the 11.67 ms window
  EXPECT_NEAR((a.coil_field_at_point_B(kOnAir + 2e-3, Vec3d(0.015, 0, 0)) - b_end).norm(), 0.0, 1e-18);
}

TEST(Actuators, ArbitrationSelectsTheCommandingBoard) {
  SimActuators a;
  a.command_duty(1, 0, 6250, 0.0);  // ADCS1: +x
  a.command_enable(1, 1, true, 0.0);
  a.command_duty(2, 1, 6250, 0.0);  // ADCS2: +y
  a.command_enable(2, 2, true, 0.0);
  ActuatorOutput o = a.evaluate(kT);  // line low: ADCS1 drives
  EXPECT_EQ(o.controlling_board, 1);
  EXPECT_GT(o.dipole_B.x(), 0.0);
  EXPECT_EQ(o.dipole_B.y(), 0.0);
  a.command_arbitration(true, kT);  // ADCS2 takes over
  EXPECT_TRUE(a.arbitration_line());
  o = a.evaluate(kT);
  EXPECT_EQ(o.controlling_board, 2);
  EXPECT_GT(o.dipole_B.y(), 0.0);
  EXPECT_LT(std::abs(o.dipole_B.x()), 1e-3 * o.dipole_B.y());  // x decays within µs
}

TEST(Actuators, OutOfOrderCommandsAreAppliedInTimeOrder) {
  SimActuators a, b;
  a.command_duty(1, 0, 6250, 0.0);
  a.command_enable(1, 1, true, 0.01);
  a.command_enable(1, 1, false, 0.05);
  b.command_enable(1, 1, false, 0.05);  // same events, pushed out of order
  b.command_duty(1, 0, 6250, 0.0);
  b.command_enable(1, 1, true, 0.01);
  const ActuatorOutput oa = a.evaluate(kT), ob = b.evaluate(kT);
  EXPECT_EQ(oa.dipole_B.x(), ob.dipole_B.x());
  EXPECT_NEAR(oa.on_fraction[0], 0.4, 1e-12);
}

TEST(Actuators, OpenCoilCarriesNoCurrent) {
  SimActuators a;
  a.set_coil_open(0, true);
  run_period(a, 1, {1}, kDutyMax, 0.0, kOnAir);
  const ActuatorOutput o = a.evaluate(kT);
  EXPECT_EQ(o.coil_power_W[0], 0.0);
  EXPECT_EQ(o.dipole_B.x(), 0.0);
  EXPECT_NEAR(o.driver_power_W[0], 5e-3 * 0.88, 1e-12);  // the driver is still enabled
}

}  // namespace
}  // namespace adcs::sim
