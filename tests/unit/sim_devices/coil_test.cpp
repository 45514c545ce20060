// Coil resistance, L/R response and field geometry against seed 001 Tables 3.8/3.10 and
// Eq. 3.7 / 3.14.
#include <gtest/gtest.h>

#include <cmath>

#include "host_sim/devices/coil_field.hpp"
#include "host_sim/devices/coil_model.hpp"
#include "host_sim/devices/sim_actuators.hpp"

namespace adcs::sim {
namespace {

using math::Vec3d;

TEST(CoilModel, AirCoilResistanceAt85CGivesTable38MaxCurrent) {
  const ActuatorConfig c = seed_actuator_config();
  // Table 3.8: 15.78 mA at 1.25 V, worst case 85 °C.
  EXPECT_NEAR(1.25 / coil_resistance(c.coils[0], 85.0), 15.78e-3, 1e-6);
  // Eq. 4.7 slope: R(−25 °C)/R(85 °C) = (1 + α(248.15 − 293))/(1 + α(358.15 − 293)).
  const double ratio = coil_resistance(c.coils[0], -25.0) / coil_resistance(c.coils[0], 85.0);
  EXPECT_NEAR(ratio, (1 + 3.93e-3 * (248.15 - 293)) / (1 + 3.93e-3 * (358.15 - 293)), 1e-12);
}

TEST(CoilModel, AirCoilDischargesTo1PercentInTable38Time) {
  const ActuatorConfig c = seed_actuator_config();
  CoilState s;
  s.configure(c.coils[0], 85.0);
  s.set_voltage(1.25);
  double ii = 0, ii2 = 0;
  s.advance(1.0, ii, ii2);  // steady state
  const double i0 = s.current();
  EXPECT_NEAR(i0, 15.78e-3, 1e-6);
  s.set_voltage(0.0);
  s.advance(0.33481e-3, ii, ii2);  // Table 3.8: 99 % discharged
  EXPECT_NEAR(s.current() / i0, 0.01, 1e-6);
}

TEST(CoilModel, IntegralsMatchNumericalQuadrature) {
  const ActuatorConfig c = seed_actuator_config();
  CoilState s;
  s.configure(c.coils[0], 30.0);
  s.set_voltage(1.0);
  const double dt = 3.0 * s.tau();
  double ii = 0, ii2 = 0;
  CoilState copy = s;
  s.advance(dt, ii, ii2);
  // midpoint rule over 20000 sub-steps of the closed form current
  double qi = 0, qi2 = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double i = copy.current_after((k + 0.5) * dt / n);
    qi += i * dt / n;
    qi2 += i * i * dt / n;
  }
  EXPECT_NEAR(ii, qi, 1e-9 * std::abs(qi));
  EXPECT_NEAR(ii2, qi2, 1e-8 * std::abs(qi2));
}

TEST(CoilField, SquareLoopOnAxisMatchesEq314) {
  // Eq. 3.14 is the exact on-axis field of a square loop: Biot–Savart must reproduce it.
  const double n = 250, i = 15.78e-3, L = 0.075;
  for (double d : {0.0, 0.01, 0.03, 0.1}) {
    const Vec3d b = n * i * square_loop_field_per_amp(Vec3d::Zero(), Vec3d::UnitZ(), L, Vec3d(0, 0, d));
    EXPECT_NEAR(b.z(), eq314_on_axis_field(n, i, L, d), 1e-12 * eq314_on_axis_field(n, i, L, 0.0)) << d;
    EXPECT_NEAR(b.x(), 0.0, 1e-15);
    EXPECT_NEAR(b.y(), 0.0, 1e-15);
  }
  // Seed 001 §3.4.3 quotes 89 321 nT at 30 mm "for a set"; Eq. 3.14 with the table values gives
  // 31.6 µT per 250-turn coil (63.2 µT for both coils): record the value we reproduce.
  EXPECT_NEAR(eq314_on_axis_field(250, 15.78e-3, 0.075, 0.03), 31.585e-6, 0.01e-6);
}

TEST(CoilField, FarFieldOfLoopIsDipole) {
  const Vec3d p(0.3, -0.2, 0.5);
  const Vec3d loop = square_loop_field_per_amp(Vec3d::Zero(), Vec3d(1, 1, 0).normalized(), 0.01, p);
  const Vec3d dip = dipole_field(Vec3d(1, 1, 0).normalized() * 1e-4, p);
  EXPECT_LT((loop - dip).norm(), 1e-4 * dip.norm());
}

TEST(CoilField, PermanentMagnetOnAxisMatchesEq37) {
  // Point dipole vs Eq. 3.7 with the Table 3.6 magnet (0.003 A m², r = 1 mm) at 5 cm.
  const Vec3d b = dipole_field(Vec3d(0, 0, 0.003), Vec3d(0, 0, 0.05));
  EXPECT_NEAR(b.z(), eq37_on_axis_field(0.003, 0.05, 0.001), 0.002 * b.z());
  EXPECT_NEAR(b.z(), 4.80e-6, 0.01e-6);  // Table 3.6 quotes 15 169 nT: not reproducible from Eq. 3.7
}

}  // namespace
}  // namespace adcs::sim
