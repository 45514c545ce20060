// H-bridge driver: duty/enable writes from control/bdot's CoilCommand, the period timing
// (on-time, discharge, measurement window), clamping to the coil limit, bad masks/timing,
// arbitration (yield and pre-emption), and the arbitration line classes.
#include "drivers/hbridge/hbridge.hpp"

#include <gtest/gtest.h>

#include "control/bdot/scaling.hpp"
#include "drivers/hbridge/arbitration.hpp"
#include "fakes.hpp"

using adcs::drivers::CoilDrive;
using adcs::drivers::HbridgeDriver;

namespace {

struct Rig {
  fakes::Pwm pwm[3];
  fakes::Gpio en[9];
  adcs::drivers::CoilOutputs out() {
    adcs::drivers::CoilOutputs o{};
    for (int i = 0; i < 3; ++i) o.pwm[i] = &pwm[i];
    for (int i = 0; i < 9; ++i) o.enable[i] = &en[i];
    return o;
  }
  std::uint16_t mask() const {
    std::uint16_t m = 0;
    for (int i = 0; i < 9; ++i) m = static_cast<std::uint16_t>(m | (en[i].level ? 1U << i : 0U));
    return m;
  }
};

CoilDrive seed_drive(std::uint16_t dx, std::uint16_t dy, std::uint16_t dz, std::uint16_t mask = 0x007) {
  CoilDrive d{};
  d.duty_per_10k[0] = dx;
  d.duty_per_10k[1] = dy;
  d.duty_per_10k[2] = dz;
  d.driver_enable_mask = mask;
  d.period_us = 100000;
  d.on_time_us = 88000;        // 88 % (seed 001 §3.4.3)
  d.measure_start_us = 88335;  // + 0.335 ms discharge (Table 3.8)
  d.measure_window_us = 11665;
  return d;
}

}  // namespace

TEST(Hbridge, TakesTheCoilCommandOfControlBdot) {
  using namespace adcs::control::bdot;
  static constexpr auto kCfg = ScalingConfig<float>::seed();
  Vec3T<float> m{0.01f, -0.005f, 0.0f};
  const CoilCommand cmd = scale<float>(m, kCfg);
  const CoilDrive d = adcs::drivers::to_drive(cmd);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d.duty_per_10k[i], cmd.duty_per_10k[i]);
  EXPECT_EQ(d.driver_enable_mask, cmd.driver_enable_mask);
  EXPECT_EQ(d.period_us, 100000U);
  EXPECT_EQ(d.on_time_us, 88000U);
  EXPECT_EQ(d.measure_start_us, 89000U);
  EXPECT_EQ(d.measure_window_us, 11000U);
  Rig r;
  HbridgeDriver hb(r.out());
  hb.init();
  hb.apply(d, 1000000, true);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(r.pwm[i].duty(), cmd.duty_per_10k[i]);
  EXPECT_EQ(r.mask(), 0x007);
  EXPECT_GT(r.pwm[0].duty(), 5000);  // +x dipole: positive voltage
  EXPECT_LT(r.pwm[1].duty(), 5000);
}

TEST(Hbridge, PeriodTimingOffEdgeAndOneMeasurementPerWindow) {
  Rig r;
  HbridgeDriver hb(r.out());
  hb.init();
  const adcs::TimeUs t0 = 2000000;
  hb.apply(seed_drive(6000, 4000, 5000), t0, true);
  const auto& w = hb.window();
  EXPECT_EQ(w.t_on_us, t0);
  EXPECT_EQ(w.t_off_us, t0 + 88000);
  EXPECT_EQ(w.t_measure_us, t0 + 88335);
  EXPECT_EQ(w.t_measure_end_us, t0 + 100000);
  EXPECT_EQ(w.t_next_us, t0 + 100000);
  int measurements = 0;
  adcs::TimeUs t_meas = 0;
  for (adcs::TimeUs t = t0; t < t0 + 100000; t += 100) {
    const bool due = hb.service(t, true);
    const bool on = t < t0 + 88000;
    EXPECT_EQ(r.mask() != 0, on) << t - t0;
    EXPECT_EQ(hb.driving(), on);
    if (due) {
      ++measurements;
      t_meas = t;
      EXPECT_EQ(r.mask(), 0);
      for (auto& p : r.pwm) EXPECT_EQ(p.duty(), 5000);  // 0 V while sampling
    }
  }
  EXPECT_EQ(measurements, 1);
  EXPECT_GE(t_meas, t0 + 88335);
  EXPECT_LT(t_meas, t0 + 88335 + 100);
  EXPECT_EQ(hb.faults().windows_missed, 0U);
}

TEST(Hbridge, MissedWindowIsCounted) {
  Rig r;
  HbridgeDriver hb(r.out());
  hb.init();
  hb.apply(seed_drive(6000, 4000, 5000), 0, true);
  EXPECT_FALSE(hb.service(100000, true));  // only polled after the window: no sample
  hb.apply(seed_drive(6000, 4000, 5000), 100000, true);
  EXPECT_EQ(hb.faults().windows_missed, 1U);
}

TEST(Hbridge, DutyIsClampedToTheCoilVoltageLimitAndMaskToNineDrivers) {
  Rig r;
  HbridgeDriver hb(r.out());
  hb.init();
  hb.apply(seed_drive(10000, 0, 6250, 0xFFFF), 0, true);
  EXPECT_EQ(r.pwm[0].duty(), 6250);  // +1.25 V
  EXPECT_EQ(r.pwm[1].duty(), 3750);  // −1.25 V
  EXPECT_EQ(r.pwm[2].duty(), 6250);
  EXPECT_EQ(hb.faults().clamped, 2U);
  EXPECT_EQ(hb.faults().bad_mask, 1U);
  EXPECT_EQ(r.mask(), 0x1FF);
}

TEST(Hbridge, InconsistentTimingKeepsCoilsOff) {
  Rig r;
  HbridgeDriver hb(r.out());
  hb.init();
  CoilDrive d = seed_drive(6000, 6000, 6000);
  d.on_time_us = 95000;  // overlaps the measurement window
  hb.apply(d, 0, true);
  EXPECT_EQ(r.mask(), 0);
  EXPECT_FALSE(hb.driving());
  EXPECT_EQ(hb.faults().bad_timing, 1U);
  d = seed_drive(6000, 6000, 6000);
  d.period_us = 0;
  hb.apply(d, 200000, true);
  EXPECT_EQ(r.mask(), 0);
  EXPECT_EQ(hb.faults().bad_timing, 2U);
}

TEST(Hbridge, NotAllowedDrivesNothingAndPreemptionSwitchesOff) {
  Rig r;
  HbridgeDriver hb(r.out());
  hb.init();
  hb.apply(seed_drive(6000, 4000, 6000), 0, false);
  EXPECT_EQ(r.mask(), 0);
  for (auto& p : r.pwm) EXPECT_EQ(p.duty(), 5000);
  EXPECT_EQ(hb.faults().yielded, 1U);
  EXPECT_TRUE(hb.service(90000, false));  // the window still comes: sampling continues
  hb.apply(seed_drive(6000, 4000, 6000), 100000, true);
  EXPECT_EQ(r.mask(), 0x007);
  hb.service(120000, false);  // the other board raised the line mid-period
  EXPECT_EQ(r.mask(), 0);
  EXPECT_FALSE(hb.driving());
  EXPECT_EQ(hb.faults().preempted, 1U);
}

TEST(Hbridge, PwmErrorsAreCounted) {
  Rig r;
  r.pwm[1].fail = true;
  HbridgeDriver hb(r.out());
  hb.init();
  EXPECT_EQ(hb.faults().pwm_errors, 1U);
  hb.apply(seed_drive(6000, 4000, 6000), 0, true);
  EXPECT_EQ(hb.faults().pwm_errors, 2U);
}

TEST(Arbitration, MonitorReadsAndOwnerDrivesTheLine) {
  fakes::Gpio line;
  adcs::drivers::ArbitrationMonitor mon(line);
  adcs::drivers::ArbitrationOwner own(line);
  EXPECT_TRUE(mon.actuators_free());
  own.claim();
  EXPECT_TRUE(line.level);
  EXPECT_TRUE(mon.other_holds());
  EXPECT_TRUE(own.held());
  own.release();
  EXPECT_FALSE(line.level);
  EXPECT_TRUE(mon.actuators_free());
}
