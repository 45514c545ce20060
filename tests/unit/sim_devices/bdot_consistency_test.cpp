// control/bdot scale() (Eq. 7.12, duty 37.5–62.5 % for ±1.25 V) drives SimActuators: the
// period-average dipole must equal the commanded dipole × on-time fraction (unsaturated), at
// the same coil temperature, for the air-core and the iron-core set.
#include <gtest/gtest.h>

#include <cmath>

#include "control/bdot/scaling.hpp"
#include "host_sim/devices/sim_actuators.hpp"

namespace adcs::sim {
namespace {

namespace bd = control::bdot;

ActuatorOutput apply(SimActuators& a, const bd::CoilCommand& cmd) {
  for (int axis = 0; axis < 3; ++axis) a.command_duty(1, coil_index(axis, 0), cmd.duty_per_10k[axis], 0.0);
  for (int d = 1; d <= 9; ++d) {
    if (cmd.driver_enable_mask & bd::driver_bit(d)) {
      a.command_enable(1, d, true, 0.0);
      a.command_enable(1, d, false, cmd.on_time_us * 1e-6);
    }
  }
  return a.evaluate(cmd.period_us * 1e-6);
}

TEST(BdotConsistency, AirCoreDutyMeansTheSameDipole) {
  bd::ScalingConfig<float> cfg = bd::ScalingConfig<float>::seed();
  cfg.driver_enable_mask = 0x03F;  // both air sets
  const bd::Vec3T<float> m{0.010f, -0.020f, 0.005f};  // [A m²], below saturation
  Stamped<float> t{30.0f, 0, true};
  const bd::CoilCommand cmd = bd::scale<float>(m, cfg, t);
  ASSERT_EQ(cmd.saturated_axes, 0);
  SimActuators a;  // 30 °C
  const ActuatorOutput o = apply(a, cmd);
  const double frac = cmd.on_time_us / static_cast<double>(cmd.period_us);
  for (int i = 0; i < 3; ++i) {
    // duty quantisation: 1/10000 of 10 V = 1 mV per step, i.e. ≤ 0.5 mV / V_axis relative
    const double v = std::abs(cmd.voltage_mV[i]) * 1e-3;
    EXPECT_NEAR(o.dipole_B[i], m[i] * frac, std::abs(m[i]) * frac * (0.0005 / v + 2e-3)) << i;
  }
}

TEST(BdotConsistency, IronCoreDutyMeansTheSameDipole) {
  bd::ScalingConfig<float> cfg = bd::ScalingConfig<float>::seed();
  cfg.set = bd::CoilSet::kIronCore;
  cfg.driver_enable_mask = 0x1C0;
  const bd::Vec3T<float> m{0.05f, -0.1f, 0.2f};
  Stamped<float> t{30.0f, 0, true};
  const bd::CoilCommand cmd = bd::scale<float>(m, cfg, t);
  ASSERT_EQ(cmd.saturated_axes, 0);
  SimActuators a;
  const ActuatorOutput o = apply(a, cmd);
  const double frac = cmd.on_time_us / static_cast<double>(cmd.period_us);
  for (int i = 0; i < 3; ++i) {
    const double v = std::abs(cmd.voltage_mV[i]) * 1e-3;
    // the iron core's 5.7 ms L/R shifts charge into the off-time but conserves ∫i (rise and
    // decay transients cancel when the tail fits the period), so the average still matches
    EXPECT_NEAR(o.dipole_B[i], m[i] * frac, std::abs(m[i]) * frac * (0.0005 / v + 2e-3)) << i;
  }
}

TEST(BdotConsistency, SaturatedDutyIsPlusMinus125V) {
  bd::ScalingConfig<float> cfg = bd::ScalingConfig<float>::seed();
  const bd::Vec3T<float> m{1.0f, -1.0f, 0.0f};
  const bd::CoilCommand cmd = bd::scale<float>(m, cfg, Stamped<float>{});
  EXPECT_EQ(cmd.duty_per_10k[0], 6250);
  EXPECT_EQ(cmd.duty_per_10k[1], 3750);
  SimActuators a;
  for (int axis = 0; axis < 3; ++axis) a.command_duty(1, axis, cmd.duty_per_10k[axis], 0.0);
  a.command_enable(1, 1, true, 0.0);
  a.command_enable(1, 2, true, 0.0);
  const ActuatorOutput o = a.evaluate(0.1);
  const double r = coil_resistance(a.config().coils[0], 30.0);
  EXPECT_NEAR(o.current_end_A[0], 1.25 / r, 1e-12);
  EXPECT_NEAR(o.current_end_A[1], -1.25 / r, 1e-12);
}

}  // namespace
}  // namespace adcs::sim
