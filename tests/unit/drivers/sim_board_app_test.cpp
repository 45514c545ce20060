// Both board applications on host_sim's device models (SimBoard: HMC6343 protocol on the I2C
// bus at 0x19/0x1A, magnetometer error model, shared SimActuators with the arbitration line):
// checks that the drivers speak the models' protocol, that the samples are taken with the
// coils quiet, that the applied (period-averaged) dipole opposes Ḃ, and that the coils follow
// ADCS2 while it holds the arbitration line. Truth: a body spinning at 5 deg/s about z in a
// fixed 36 uT field (no orbit, no dynamics: the field does not react to the dipole).
#include <gtest/gtest.h>

#include <cmath>

#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "host_sim/devices/sim_board.hpp"

namespace {

using adcs::TimeUs;
using adcs::math::Vec3d;

constexpr double kRate = 5.0 * 3.14159265358979323846 / 180.0;  // [rad/s] about body z

Vec3d field_B_T(double t_s) {
  const double a = kRate * t_s;
  const Vec3d b_N(20e-6, 5e-6, 30e-6);
  return Vec3d(std::cos(a) * b_N.x() + std::sin(a) * b_N.y(), -std::sin(a) * b_N.x() + std::cos(a) * b_N.y(),
               b_N.z());
}

adcs::fw::BoardHardware hardware(adcs::sim::SimBoard& sb) {
  adcs::fw::BoardHardware hw{sb.clock(), sb.arbitration()};
  for (int u = 0; u < 2; ++u) {
    hw.mag_bus[u] = &sb.i2c();  // one bus, two addresses (SimBoard: 0x19, 0x1A)
    hw.mag_addr7[u] = adcs::sim::kMagAddr7[u];
  }
  for (int a = 0; a < 3; ++a) hw.coils.pwm[a] = &sb.coil_pwm(a, 0);  // shared per-axis PWM
  for (int d = 1; d <= 9; ++d) hw.coils.enable[d - 1] = &sb.driver_enable(d);
  return hw;
}

struct Rig {
  adcs::sim::SimActuators act;
  adcs::sim::SimBoard b1{adcs::sim::default_board_config(1, 11), act};
  adcs::sim::SimBoard b2{adcs::sim::default_board_config(2, 22), act};
  adcs::fw::Adcs1App app1{hardware(b1)};
  adcs::fw::Adcs2App app2{hardware(b2)};
  double sum_m_dot_bdot = 0.0;
  int periods = 0, periods_board2 = 0, periods_driven = 0;
  double max_err_T = 0.0;

  void run(TimeUs until_us) {
    for (TimeUs t = next_; t < until_us; t += 1000) {
      adcs::sim::DeviceTruth tr;
      tr.t_s = static_cast<double>(t) * 1e-6;
      tr.b_B = field_B_T(tr.t_s);
      tr.omega_BN_B = Vec3d(0.0, 0.0, kRate);
      for (auto* b : {&b1, &b2}) {
        b->set_time_us(t);
        b->update_truth(tr);
      }
      app1.poll();
      app2.poll();
      if (t % 100000 == 0 && t > 0) period_end(tr.t_s);
    }
    next_ = until_us;
  }

  void period_end(double t_s) {
    const adcs::sim::ActuatorOutput o = act.evaluate(0.1);
    const Vec3d bdot = field_B_T(t_s - 0.05).cross(Vec3d(0.0, 0.0, kRate));  // Ḃ_B = B_B × ω
    sum_m_dot_bdot += o.dipole_B.dot(bdot);
    ++periods;
    periods_board2 += o.controlling_board == 2 ? 1 : 0;
    periods_driven += o.dipole_B.norm() > 1e-4 ? 1 : 0;
    const auto& tm = app1.telemetry();
    if (tm.b_valid) {
      const Vec3d meas(tm.b_B_nT[0] * 1e-9, tm.b_B_nT[1] * 1e-9, tm.b_B_nT[2] * 1e-9);
      max_err_T = std::max(max_err_T, (meas - field_B_T(static_cast<double>(tm.b_t_us) * 1e-6)).norm());
    }
  }

 private:
  TimeUs next_ = 0;
};

}  // namespace

TEST(SimBoardDetumble, Adcs1AloneDrivesTheCoilsAgainstBdot) {
  Rig r;
  r.app2.set_detumble_enabled(false);
  ASSERT_EQ(r.app1.init(), adcs::Status::Ok);
  ASSERT_EQ(r.app2.init(), adcs::Status::Ok);
  r.run(30000000);
  const auto& m0 = r.app1.detumble().magnetometer(0).faults();
  const auto& m1 = r.app1.detumble().magnetometer(1).faults();
  EXPECT_EQ(m0.io + m0.timeouts + m0.too_early + m0.range, 0U);
  EXPECT_EQ(m1.io + m1.timeouts + m1.too_early + m1.range, 0U);
  EXPECT_EQ(m0.samples, 299U);
  EXPECT_EQ(r.app1.detumble().hbridge().faults().windows_missed, 0U);
  EXPECT_EQ(r.app1.arbitration_yields(), 0U);
  EXPECT_EQ(r.periods_board2, 0);
  EXPECT_GT(r.periods_driven, 250);
  // The applied dipole opposes Ḃ (energy decreases: ω·N = m·Ḃ < 0, seed 001 Eq. 7.10).
  EXPECT_LT(r.sum_m_dot_bdot, 0.0);
  // Samples taken with the coils quiet: error = sensor noise (3° model, ~2 uT per axis) +
  // the magnet (< 1 uT at the sensors); a coil left on would add tens of uT.
  EXPECT_LT(r.max_err_T, 15e-6);
  const auto& v = r.app1.detumble().voter().faults();
  EXPECT_GT(v.agree + v.disagree_resolved, 280U);
}

TEST(SimBoardDetumble, Adcs2HoldsTheLineAndAdcs1KeepsOff) {
  Rig r;
  ASSERT_EQ(r.app1.init(), adcs::Status::Ok);
  ASSERT_EQ(r.app2.init(), adcs::Status::Ok);
  r.run(10000000);
  EXPECT_TRUE(r.app2.arbitration_held());
  EXPECT_GE(r.periods_board2, 98);  // from the first ADCS2 control slot on
  EXPECT_GE(r.app1.arbitration_yields(), 98U);
  EXPECT_FALSE(r.app1.detumble().hbridge().driving());
  EXPECT_LT(r.sum_m_dot_bdot, 0.0);
  // ADCS2 stops: the line drops and ADCS1 takes over at its next period.
  r.app2.set_detumble_enabled(false);
  const int before = r.periods_board2;
  r.run(12000000);
  EXPECT_FALSE(r.app2.arbitration_held());
  EXPECT_LE(r.periods_board2 - before, 2);
  EXPECT_TRUE(r.app1.telemetry().actuators_allowed);
}
