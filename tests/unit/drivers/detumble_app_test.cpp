// End to end through the board applications with fake HAL devices: two HMC6343-protocol
// magnetometers on fake I2C buses seeing a spinning body in a fixed field, fake PWM channels
// and enables, the arbitration line. Nominal chain (sample in the quiet window, m·Ḃ < 0,
// duty limits), arbitration on both boards, and bad input: dropped transfers, saturated and
// out-of-range samples, a stuck sensor, one unit spiking, garbage from both units.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "fake_board.hpp"
#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/adcs2/adcs2_app.hpp"

namespace {

using adcs::TimeUs;

constexpr double kPi = 3.14159265358979323846;
constexpr double kRate = 5.0 * kPi / 180.0;  // [rad/s] spin about body z
// Fixed field in N [uT]; the body spins about z: b_B(t) = Rz(−ω t) b_N.
void field_uT(TimeUs t, double b[3]) {
  const double a = kRate * static_cast<double>(t) * 1e-6;
  const double bx = 20.0, by = 5.0, bz = 30.0;
  b[0] = std::cos(a) * bx + std::sin(a) * by;
  b[1] = -std::sin(a) * bx + std::cos(a) * by;
  b[2] = bz;
}

enum class Fault { kNone, kNackRead, kNackWrite, kSaturated, kStuck, kSpike, kGarbage };

struct Board {
  fakes::Clock clock;
  fakes::Pwm pwm[3];
  fakes::Gpio en[9];
  fakes::Gpio arb;
  Fault fault[2] = {Fault::kNone, Fault::kNone};
  std::int16_t stuck_value[3] = {-500, 400, 100};  // > 15 uT from the field: disagreement
  std::mt19937 rng{7};
  std::vector<TimeUs> sample_times;
  int samples_with_coils_on = 0;
  fakes::Hmc6343Bus bus[2] = {fakes::Hmc6343Bus(&clock, [this](TimeUs t, std::int16_t c[3]) { source(0, t, c); }),
                              fakes::Hmc6343Bus(&clock, [this](TimeUs t, std::int16_t c[3]) { source(1, t, c); })};

  void source(int unit, TimeUs t, std::int16_t c[3]) {
    if (unit == 0) {
      sample_times.push_back(t);
      for (auto& e : en) samples_with_coils_on += e.level ? 1 : 0;
    }
    double b[3];
    field_uT(t, b);
    for (int i = 0; i < 3; ++i) c[i] = static_cast<std::int16_t>(std::lround(b[i] * 10.0));  // 0.1 uT/count
    switch (fault[unit]) {
      case Fault::kSaturated: c[1] = 32767; break;
      case Fault::kStuck:
        for (int i = 0; i < 3; ++i) c[i] = stuck_value[i];
        break;
      case Fault::kSpike: c[0] = static_cast<std::int16_t>(c[0] + 400); break;  // +40 uT, in range
      case Fault::kGarbage:
        for (int i = 0; i < 3; ++i) c[i] = static_cast<std::int16_t>(rng());
        break;
      default: break;
    }
  }

  adcs::fw::BoardHardware hw() { return fakes::board_hardware(clock, arb, bus, pwm, en); }
  void set_fault(int unit, Fault f) {
    fault[unit] = f;
    bus[unit].nack_reads = f == Fault::kNackRead;
    bus[unit].nack_writes = f == Fault::kNackWrite;
  }
  std::uint16_t mask() const {
    std::uint16_t m = 0;
    for (int i = 0; i < 9; ++i) m = static_cast<std::uint16_t>(m | (en[i].level ? 1U << i : 0U));
    return m;
  }
  template <class App>
  void run(App& app, TimeUs until_us) {
    for (; clock.t_us < until_us; clock.t_us += 1000) app.poll();
  }
  void expect_duty_within_limits() const {
    for (const auto& p : pwm) {
      EXPECT_GE(p.min_seen, 3750);  // −1.25 V (seed 001 §3.4.3 / §7.3)
      EXPECT_LE(p.max_seen, 6250);  // +1.25 V
    }
  }
};

// Ḃ_B = b_B × ω for a fixed inertial field and body rate ω = (0, 0, kRate).
void bdot_uT_s(TimeUs t, double d[3]) {
  double b[3];
  field_uT(t, b);
  d[0] = b[1] * kRate;
  d[1] = -b[0] * kRate;
  d[2] = 0.0;
}

double m_dot_bdot(const adcs::fw::DetumbleTelemetry& tm) {
  double d[3];
  bdot_uT_s(tm.b_t_us, d);
  double s = 0.0;
  for (int i = 0; i < 3; ++i) s += tm.m_B_uAm2[i] * 1e-6 * d[i];
  return s;
}

constexpr std::int32_t kMmaxUAm2 = 22190;  // 250 · 0.075² · 15.78 mA = 0.022190 A m² (Table 3.8)

template <class App>
void expect_dipole_within_limit(const App& app) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(std::abs(app.telemetry().m_B_uAm2[i]), kMmaxUAm2 + 1);
  }
}

}  // namespace

TEST(Adcs1Detumble, NominalChainSamplesInTheQuietWindowAndOpposesBdot) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  ASSERT_TRUE(app.detumble_enabled());
  bd.run(app, 19950000);  // 19.95 s: inside the on-time of period 200
  EXPECT_EQ(bd.mask(), 0x007);  // drivers 1–3 (Table H.2 defaults)
  bd.run(app, 20000000);  // 19.999 s: measurement window, coils off
  EXPECT_EQ(bd.mask(), 0);
  const auto& tm = app.telemetry();
  EXPECT_EQ(tm.steps, 200U);
  EXPECT_TRUE(tm.b_valid);
  EXPECT_EQ(tm.vote, adcs::drivers::MagVote::kAverage);
  EXPECT_EQ(tm.verdict, adcs::control::bdot::SampleVerdict::kAccepted);
  EXPECT_TRUE(tm.m_valid);
  // Field telemetry within one count (100 nT) of the truth at the sample time.
  double b[3];
  field_uT(tm.b_t_us, b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(tm.b_B_nT[i], b[i] * 1000.0, 100.0) << i;
  // B-dot: the dipole opposes Ḃ (ω·N = m·Ḃ < 0, seed 001 Eq. 7.10–7.11).
  EXPECT_LT(m_dot_bdot(tm), 0.0);
  // Samples only in the window: coils off, 88.335 ms after the actuation start, 100 ms apart.
  EXPECT_EQ(bd.samples_with_coils_on, 0);
  ASSERT_GE(bd.sample_times.size(), 199U);
  for (std::size_t k = 0; k < bd.sample_times.size(); ++k) {
    EXPECT_EQ(bd.sample_times[k] % 100000, 89000U) << k;  // first poll at/after 88.335 ms
  }
  // Only the first period lacks a sample (nothing requested yet).
  const auto& f = app.detumble().bdot().faults();
  EXPECT_EQ(f.missing, 1U);
  EXPECT_EQ(f.invalid + f.stuck + f.out_of_order + f.gaps, 0U);
  EXPECT_EQ(app.detumble().hbridge().faults().windows_missed, 0U);
  EXPECT_EQ(app.detumble().magnetometer(0).faults().samples, 199U);
  EXPECT_EQ(app.detumble().magnetometer(1).faults().io, 0U);
  bd.expect_duty_within_limits();
  EXPECT_EQ(app.counters().slow_cycles, 20U);
}

TEST(Adcs1Detumble, ModeFlagOffKeepsCoilsOffButSampling) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  app.set_detumble_enabled(false);
  bd.run(app, 3000000);
  for (const auto& e : bd.en) EXPECT_EQ(e.writes > 0 && e.level, false);
  EXPECT_TRUE(app.telemetry().b_valid);
  EXPECT_FALSE(app.telemetry().enabled);
  app.set_detumble_enabled(true);
  bd.run(app, 3050000);
  EXPECT_EQ(bd.mask(), 0x007);
}

TEST(Adcs1Detumble, ArbitrationLineHighMeansHandsOff) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 2050000);
  EXPECT_EQ(bd.mask(), 0x007);
  bd.arb.level = true;  // ADCS2 takes the actuators mid-period
  bd.clock.t_us += 1000;
  app.poll();
  EXPECT_EQ(bd.mask(), 0);  // switched off at the next poll, not at the next period
  std::uint32_t en_high = 0;
  for (; bd.clock.t_us < 5000000; bd.clock.t_us += 1000) {
    app.poll();
    en_high += bd.mask() != 0 ? 1U : 0U;
  }
  EXPECT_EQ(en_high, 0U);
  EXPECT_GE(app.arbitration_yields(), 29U);
  EXPECT_FALSE(app.telemetry().actuators_allowed);
  EXPECT_TRUE(app.telemetry().b_valid);  // still sampling
  bd.arb.level = false;
  bd.run(app, 5150000);
  EXPECT_EQ(bd.mask(), 0x007);
}

TEST(Adcs2Detumble, RaisesArbitrationWhileDrivingAndFloatChainOpposesBdot) {
  Board bd;
  adcs::fw::Adcs2App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  EXPECT_FALSE(bd.arb.level);
  bd.run(app, 10000000);
  EXPECT_TRUE(bd.arb.level);
  EXPECT_TRUE(app.arbitration_held());
  EXPECT_LT(m_dot_bdot(app.telemetry()), 0.0);
  EXPECT_EQ(bd.samples_with_coils_on, 0);
  bd.expect_duty_within_limits();
  app.set_detumble_enabled(false);
  bd.run(app, 10200000);
  EXPECT_FALSE(bd.arb.level);
  EXPECT_EQ(bd.mask(), 0);
}

// The realised dipole for the estimator (DetumbleTelemetry::m_avg_B_uAm2, issue H): command
// within ±m_max times the air-core on-time 8800/10000 (Table 3.8 timing) while driving, 0 when
// the coils are off.
TEST(Adcs2Detumble, RealisedDipoleIsTheCommandTimesTheOnTime) {
  Board bd;
  adcs::fw::Adcs2App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 10000000);
  const adcs::fw::DetumbleTelemetry& tm = app.telemetry();
  int nonzero = 0;
  for (int i = 0; i < 3; ++i) {
    const std::int64_t m = std::max<std::int64_t>(-kMmaxUAm2, std::min<std::int64_t>(kMmaxUAm2, tm.m_B_uAm2[i]));
    EXPECT_NEAR(tm.m_avg_B_uAm2[i], m * 8800 / 10000, 1) << "axis " << i;
    nonzero += tm.m_avg_B_uAm2[i] != 0 ? 1 : 0;
  }
  EXPECT_GE(nonzero, 2);  // B-dot drives x and y for a spin about z
  app.set_detumble_enabled(false);
  bd.run(app, 10200000);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(app.telemetry().m_avg_B_uAm2[i], 0);
}

// ---- bad input (issue D acceptance) ----

TEST(Adcs1BadInput, DroppedTransfersOnOneUnitUseTheOther) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 2000000);
  bd.set_fault(0, Fault::kNackRead);
  bd.run(app, 3000000);
  EXPECT_EQ(app.telemetry().vote, adcs::drivers::MagVote::kSingleB);
  EXPECT_TRUE(app.telemetry().m_valid);
  EXPECT_EQ(app.detumble().magnetometer(0).faults().io, 10U);
  bd.set_fault(0, Fault::kNackWrite);
  bd.run(app, 4000000);
  EXPECT_EQ(app.detumble().magnetometer(0).faults().io, 20U);
  EXPECT_TRUE(app.telemetry().m_valid);
  // Reads failed at the slots 2.0..2.9 s (10), then the requests of 3.089..3.889 s were
  // NACKed so the slots 3.1..3.9 s had no request (9); the 3.0 s read succeeded.
  EXPECT_EQ(app.detumble().voter().faults().single, 19U);
}

TEST(Adcs1BadInput, BothUnitsDroppedHoldsThenZeroesTheDipole) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 2000000);
  const std::int32_t m_before = app.telemetry().m_B_uAm2[0];
  EXPECT_NE(m_before, 0);
  bd.set_fault(0, Fault::kNackRead);
  bd.set_fault(1, Fault::kNackRead);
  bd.run(app, 2100000);  // one rejected period: dipole held (hold_steps = 2)
  EXPECT_FALSE(app.telemetry().m_valid);
  EXPECT_EQ(app.telemetry().m_B_uAm2[0], m_before);
  bd.run(app, 2600000);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(app.telemetry().m_B_uAm2[i], 0);
  for (const auto& p : bd.pwm) EXPECT_EQ(p.duty(), 5000);  // zero dipole = 0 V
  EXPECT_EQ(app.telemetry().verdict, adcs::control::bdot::SampleVerdict::kMissing);
  EXPECT_GE(app.detumble().bdot().faults().missing, 6U);
  EXPECT_EQ(app.detumble().voter().faults().none, 1U + 6U);  // first period + 2.0..2.5 s
  // Recovery: samples return, the filter re-seeds after the gap, then B-dot works again.
  bd.set_fault(0, Fault::kNone);
  bd.set_fault(1, Fault::kNone);
  bd.run(app, 4000000);
  EXPECT_TRUE(app.telemetry().m_valid);
  EXPECT_LT(m_dot_bdot(app.telemetry()), 0.0);
  bd.expect_duty_within_limits();
}

TEST(Adcs1BadInput, SaturatedSampleOnOneUnitIsRangeFaultOtherUsed) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 1000000);
  bd.set_fault(1, Fault::kSaturated);
  bd.run(app, 2000000);
  // Samples latched at 1.089..1.889 s (read at 1.1..1.9 s); the 1.0 s read was latched before.
  EXPECT_EQ(app.detumble().magnetometer(1).faults().range, 9U);
  EXPECT_EQ(app.telemetry().vote, adcs::drivers::MagVote::kSingleA);
  EXPECT_TRUE(app.telemetry().m_valid);
  bd.set_fault(0, Fault::kSaturated);
  bd.run(app, 3000000);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(app.telemetry().m_B_uAm2[i], 0);
  EXPECT_FALSE(app.telemetry().b_valid);
  bd.expect_duty_within_limits();
}

TEST(Adcs1BadInput, StuckSensorIsDroppedAfterTenSamples) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 1000000);
  bd.set_fault(0, Fault::kStuck);  // far from B's values: disagreement first, then stuck
  bd.run(app, 3000000);
  // 19 stuck reads (latched 1.089..2.889 s); the first 9 pass the driver's check.
  EXPECT_EQ(app.detumble().magnetometer(0).faults().stuck, 10U);
  EXPECT_EQ(app.telemetry().vote, adcs::drivers::MagVote::kSingleB);
  EXPECT_GE(app.detumble().voter().faults().blamed[0], 1U);
  EXPECT_TRUE(app.telemetry().m_valid);
  EXPECT_LT(m_dot_bdot(app.telemetry()), 0.0);
  bd.set_fault(1, Fault::kStuck);  // both stuck: no sample, zero dipole
  bd.run(app, 5000000);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(app.telemetry().m_B_uAm2[i], 0);
  bd.expect_duty_within_limits();
}

TEST(Adcs1BadInput, SpikeOnOneUnitIsOutvotedByHistory) {
  Board bd;
  adcs::fw::Adcs1App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 2000000);
  bd.set_fault(1, Fault::kSpike);
  bd.run(app, 2200000);  // the 2.1 s slot reads the first spiked sample
  EXPECT_EQ(app.telemetry().vote, adcs::drivers::MagVote::kPickedA);
  EXPECT_EQ(app.detumble().voter().faults().blamed[1], 1U);
  EXPECT_TRUE(app.telemetry().m_valid);
}

template <class App>
void garbage_run() {
  Board bd;
  App app(bd.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  bd.run(app, 1000000);
  bd.set_fault(0, Fault::kGarbage);
  bd.set_fault(1, Fault::kGarbage);
  for (; bd.clock.t_us < 61000000; bd.clock.t_us += 1000) {
    app.poll();
    expect_dipole_within_limit(app);
  }
  bd.expect_duty_within_limits();
  const auto& mf = app.detumble().magnetometer(0).faults();
  EXPECT_GT(mf.range, 500U);  // random int16 is beyond ±2000 counts on some axis 94 % of the time
}

TEST(Adcs1BadInput, GarbageFromBothUnitsNeverExceedsCoilLimits) { garbage_run<adcs::fw::Adcs1App>(); }
TEST(Adcs2BadInput, GarbageFromBothUnitsNeverExceedsCoilLimits) { garbage_run<adcs::fw::Adcs2App>(); }

TEST(NullHardware, NackingBusCountsFaultsAndCommandsZero) {
  fakes::Clock clock;
  adcs::fw::Adcs1App app(clock);
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  for (; clock.t_us < 3000000; clock.t_us += 1000) app.poll();
  EXPECT_EQ(app.counters().control_cycles, 30U);
  EXPECT_EQ(app.detumble().magnetometer(0).faults().io, 30U);  // every request (0.089..2.989 s) NACKed
  for (int i = 0; i < 3; ++i) EXPECT_EQ(app.telemetry().m_B_uAm2[i], 0);
  EXPECT_FALSE(app.telemetry().b_valid);
}
