// FDI detectors and supervisor with synthetic sequences. Acceptance (§6.7): an injected
// magnetometer failure is detected within 10 s and the supervisor switches to the redundant unit.
#include "modes/fdi.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "tests/support/verify.hpp"

namespace adcs::modes {
namespace {

constexpr double kDt = 0.1;  // [s] 10 Hz magnetometer sampling

/// Field seen by a body turning at rate_dps about a tilted axis: amplitude b_nT (default
/// 40 µT), noise sigma n (default 60 nT), quantised to the HMC6343's 100 nT count
/// (host_sim/devices, seed 001 §3.2).
struct FieldGen {
  double rate_dps;
  std::mt19937_64 rng;
  std::normal_distribution<double> n{0.0, 60.0};
  double b_nT = 40000.0;
  void sample(double t, std::int32_t out[3]) {
    const double a = rate_dps * 3.14159265358979 / 180.0 * t;
    const double b[3] = {b_nT * std::cos(a), b_nT * std::sin(a) * 0.8, b_nT * std::sin(a) * 0.6 + 5000.0};
    for (int i = 0; i < 3; ++i) out[i] = static_cast<std::int32_t>(std::lround((b[i] + n(rng)) / 100.0) * 100);
  }
};

enum class Inject { Stuck, Dead, Noisy, Bus };

/// Returns the detection latency [s] of a failure injected on unit 0 at t_fail (or -1).
double run_injection(Inject kind, double t_fail, unsigned seed, Supervisor& sup) {
  FieldGen g{1.0, std::mt19937_64(seed)};
  FieldGen g1{1.0, std::mt19937_64(seed + 7)};
  std::mt19937_64 rng(seed + 99);
  std::normal_distribution<double> big(0.0, 3000.0);
  std::int32_t frozen[3] = {0, 0, 0};
  for (int k = 0; k < 20000; ++k) {
    const double t = k * kDt;
    std::int32_t b[3], b1[3];
    g.sample(t, b);
    g1.sample(t, b1);
    bool ok = true;
    if (t >= t_fail) {
      switch (kind) {
        case Inject::Stuck: std::copy(frozen, frozen + 3, b); break;
        case Inject::Dead: b[0] = b[1] = b[2] = 0; break;
        case Inject::Noisy:
          for (auto& x : b) x += static_cast<std::int32_t>(big(rng));
          break;
        case Inject::Bus: ok = false; break;
      }
    } else {
      std::copy(b, b + 3, frozen);
    }
    sup.mag_sample(0, ok, b);
    sup.mag_sample(1, true, b1);
    if (sup.mag_fault(0) != SensorFault::None) return t < t_fail ? -1.0 : t - t_fail;
  }
  return -1.0;
}

TEST(Fdi, HealthyHourNoFalseAlarm) {
  for (double rate : {0.0, 0.1, 1.0, 10.0, 30.0}) {
    SensorMonitor m;
    FieldGen g{rate, std::mt19937_64(42)};
    for (int k = 0; k < 36000; ++k) {
      std::int32_t b[3];
      g.sample(k * kDt, b);
      ASSERT_EQ(m.update(true, b), SensorFault::None) << "rate " << rate << " deg/s, sample " << k;
    }
  }
}

/// Feeds m with FieldGen samples (0.1 deg/s, amplitude b_nT) carrying the seed's angular noise
/// (per-axis σ = |B| sin 3°, seed 001 §4.6.1, host_sim/devices/magnetometer_model.hpp) plus
/// extra_nT white noise; returns the sample index at which the monitor latched (or -1).
int samples_until_mag_fault(SensorMonitor& m, double b_nT, double extra_nT, int n, unsigned seed) {
  const double sigma = std::hypot(b_nT * std::sin(3.0 * 3.14159265358979 / 180.0), extra_nT);
  FieldGen g{0.1, std::mt19937_64(seed), std::normal_distribution<double>(0.0, sigma), b_nT};
  for (int k = 0; k < n; ++k) {
    std::int32_t v[3];
    g.sample(k * kDt, v);
    if (m.update(true, v) != SensorFault::None) return k;
  }
  return -1;
}

// The firmware's limit (kMagNoiseD2Limit_nT2) at the strongest LEO field (65 µT): no false
// alarm in 10 h of healthy samples; the previous limit 6·(6 µT)², sized at 36 µT, latches in
// the same sequence (pointing_nadir.toml false alarms at the 48 µT orbit maximum).
TEST(Fdi, FlightMagNoiseLimitHasNoFalseAlarmAtTheStrongestField) {
  SensorHealthConfig c;
  c.noise_d2_limit = kMagNoiseD2Limit_nT2;
  SensorMonitor flight(c);
  EXPECT_EQ(samples_until_mag_fault(flight, 65000.0, 0.0, 360000, 3), -1);
  c.noise_d2_limit = 6LL * 6000 * 6000;
  SensorMonitor old(c);
  EXPECT_GE(samples_until_mag_fault(old, 65000.0, 0.0, 360000, 3), 0);
}

// A unit with 10 µT extra noise (in a 20 µT field) latches Noisy within two 32-sample windows.
TEST(Fdi, FlightMagNoiseLimitDetects10uTNoise) {
  SensorHealthConfig c;
  c.noise_d2_limit = kMagNoiseD2Limit_nT2;
  for (unsigned seed = 0; seed < 20; ++seed) {
    SensorMonitor m(c);
    const int k = samples_until_mag_fault(m, 20000.0, 10000.0, 1000, seed);
    EXPECT_GE(k, 0);
    EXPECT_LT(k, 64) << "seed " << seed;
    EXPECT_EQ(m.fault(), SensorFault::Noisy);
  }
}

TEST(Fdi, EachMagnetometerFailureDetectedAndIsolated) {
  const Inject kinds[] = {Inject::Stuck, Inject::Dead, Inject::Noisy, Inject::Bus};
  const SensorFault want[] = {SensorFault::Stuck, SensorFault::OutOfRange, SensorFault::Noisy, SensorFault::Bus};
  for (int i = 0; i < 4; ++i) {
    Supervisor sup(SupervisorConfig{});
    const double lat = run_injection(kinds[i], 300.0, 5, sup);
    EXPECT_GE(lat, 0.0);
    EXPECT_LE(lat, 10.0);
    EXPECT_EQ(sup.mag_fault(0), want[i]);
    EXPECT_EQ(sup.active_mag(), 1) << "switched to the redundant magnetometer";
    EXPECT_EQ(sup.faults() & kFaultNoMagnetometer, 0);
    bool switched = false;
    FdiEvent e;
    while (sup.events().pop(e)) switched = switched || (e.kind == FdiEventKind::MagSwitched && e.detail == 1);
    EXPECT_TRUE(switched);
  }
}

// Acceptance: injected magnetometer failure detected within 10 s, over seeds and kinds.
TEST(Fdi, InjectedMagnetometerFailureWithin10s) {
  const int runs = adcs::test::scaled(20, 200);
  double worst = 0.0;
  int detected = 0, total = 0;
  for (int r = 0; r < runs; ++r) {
    for (Inject kind : {Inject::Stuck, Inject::Dead, Inject::Noisy, Inject::Bus}) {
      Supervisor sup(SupervisorConfig{});
      std::mt19937_64 rng(static_cast<unsigned>(r));
      const double t_fail = 60.0 + static_cast<double>(rng() % 1000);
      const double lat = run_injection(kind, t_fail, static_cast<unsigned>(r * 4 + static_cast<int>(kind)), sup);
      ++total;
      if (lat >= 0.0 && lat <= 10.0) ++detected;
      worst = std::max(worst, lat < 0 ? 1e9 : lat);
    }
  }
  EXPECT_EQ(detected, total);
  std::printf("magnetometer FDI: %d/%d injected failures detected, worst latency %.1f s\n", detected, total, worst);
  adcs::test::report("F.fdi.mag_failure_latency_max", worst, "s", "<= 10 s", detected == total && worst <= 10.0);
}

TEST(Fdi, BothMagnetometersLostDrivesModeMachineToIdle) {
  Supervisor sup(SupervisorConfig{});
  const std::int32_t z[3] = {0, 0, 0};
  for (int k = 0; k < 30; ++k) {
    sup.mag_sample(0, true, z);
    sup.mag_sample(1, false, z);
  }
  EXPECT_EQ(sup.active_mag(), -1);
  EXPECT_NE(sup.faults() & kFaultNoMagnetometer, 0);
  ModeMachine m(ModeConfig{});
  m.power_on(0, ResetCause::PowerOn, ModePersist{});
  StepInput in;
  in.t_ms = 100;
  in.diag = DiagResult::Pass;
  m.step(in);
  ASSERT_TRUE(m.request(200, Mode::Detumble).accepted);
  in.t_ms = 300;
  in.faults = sup.faults();
  m.step(in);
  EXPECT_EQ(m.mode(), Mode::Idle);
  EXPECT_FALSE(m.actuators_allowed());
}

TEST(Fdi, IntermittentBusFailuresAccumulate) {
  SensorMonitor m;
  const std::int32_t b[3] = {30000, 1000, 2000};
  std::int32_t v[3];
  int k = 0;
  for (; k < 10000 && m.fault() == SensorFault::None; ++k) {
    std::copy(b, b + 3, v);
    v[0] += (k % 2) * 100;  // not stuck
    (void)m.update(k % 5 != 0, v);  // 20 % failures, never 10 in a row
  }
  EXPECT_EQ(m.fault(), SensorFault::Bus);
  // +8 per failure, -1 per success: +4 per 5 samples -> 200 after about 250 samples.
  EXPECT_NEAR(k, 250, 10);
}

CoilTrial trial(std::int32_t expected, std::int32_t measured, bool cur_valid, std::int32_t mA) {
  CoilTrial t{{expected, 0, 0}, {measured, 50, -30}, cur_valid, mA};
  return t;
}

TEST(Fdi, CoilOpenShortAndWorkingSetSwitching) {
  Supervisor sup(SupervisorConfig{});
  EXPECT_EQ(sup.driver_mask(), 0x007) << "Table H.2 defaults: drivers 1-3";
  for (int i = 0; i < 10; ++i) sup.coil_trial(0, trial(2000, 1900, true, 15));
  EXPECT_EQ(sup.coil_fault(0), CoilFault::None);
  sup.coil_trial(0, trial(2000, 100, true, 0));
  sup.coil_trial(0, trial(2000, 100, true, 0));
  EXPECT_EQ(sup.coil_fault(0), CoilFault::None) << "needs fail_limit consecutive failures";
  sup.coil_trial(0, trial(2000, 100, true, 0));
  EXPECT_EQ(sup.coil_fault(0), CoilFault::Open);
  EXPECT_EQ(sup.driver_mask(), 0x00E) << "X axis: second half (driver 4)";
  for (int i = 0; i < 3; ++i) sup.coil_trial(3, trial(2000, -50, true, 80));
  EXPECT_EQ(sup.coil_fault(3), CoilFault::Shorted);
  EXPECT_EQ(sup.driver_mask(), 0x046) << "X axis: iron core (driver 7)";
  EXPECT_EQ(sup.faults() & kFaultNoActuators, 0);
  for (int i = 0; i < 3; ++i) sup.coil_trial(6, trial(2000, 0, false, 0));
  EXPECT_EQ(sup.coil_fault(6), CoilFault::NoField);
  EXPECT_NE(sup.faults() & kFaultNoActuators, 0) << "no driver left on X";
  sup.ground_enable(0);  // ADCS2_EN_DRIVER_1 overrides the supervisor
  EXPECT_EQ(sup.driver_mask(), 0x007);
  EXPECT_EQ(sup.faults() & kFaultNoActuators, 0);
  sup.ground_disable(1);  // ADCS2_DIS_DRIVER_2
  EXPECT_EQ(sup.driver_mask(), 0x015) << "Y axis: second half (driver 5)";
}

TEST(Fdi, IronCoreSetPreferred) {
  SupervisorConfig c;
  c.magnetorquer_set = 2;  // ADCS2_USE_MAGNETORQUER_SET_2
  Supervisor sup(c);
  EXPECT_EQ(sup.driver_mask(), 0x1C0);
}

TEST(Fdi, GyroFaultOnlyMattersOnAdcs2) {
  for (Board b : {Board::Adcs1, Board::Adcs2}) {
    SupervisorConfig c;
    c.board = b;
    c.gyro = kAdcs2GyroHealth;
    Supervisor sup(c);
    GyroReading r{};  // read_ok = 0: every axis unreadable
    for (int k = 0; k < 10; ++k) sup.gyro_sample(r);
    EXPECT_EQ(sup.gyro_failed(), 0x7);
    EXPECT_EQ(sup.faults() & kFaultNoPointingSensors, b == Board::Adcs2 ? kFaultNoPointingSensors : 0);
  }
}

/// ADCS2 gyro as the ADC sees it (sim_board.hpp kAdcGyro: 1.35 V + 15 mV/(°/s), 16 bit 3.3 V):
/// rate rate_dps per axis, white noise sigma_dps (seed 001 §4.6.3: 0.2 °/s), ADC noise 1 count.
struct GyroGen {
  double rate_dps = 5.0;
  double sigma_dps[3] = {0.2, 0.2, 0.2};
  std::mt19937_64 rng{7};
  std::normal_distribution<double> n{0.0, 1.0};
  bool frozen[3] = {false, false, false};
  double frozen_v[3] = {0, 0, 0};
  GyroReading sample() {
    GyroReading r{};
    r.read_ok = 0x7;
    for (int a = 0; a < 3; ++a) {
      const double w = rate_dps + sigma_dps[a] * n(rng);
      double v = 1.35 + 0.015 * w;
      if (frozen[a]) v = frozen_v[a];
      else frozen_v[a] = v;
      const double counts = v / 3.3 * 65535.0 + n(rng);
      r.counts[a] = static_cast<std::uint16_t>(std::lround(counts));
      r.w_mdps[a] = static_cast<std::int32_t>(std::lround(((r.counts[a] * 3.3 / 65535.0) - 1.35) / 0.015 * 1000.0));
    }
    return r;
  }
};

/// Feeds g until a gyro axis latches (at most 1000 samples); returns the samples fed.
int samples_until_gyro_fault(Supervisor& sup, GyroGen& g) {
  int k = 0;
  while (sup.gyro_failed() == 0 && k < 1000) {
    sup.gyro_sample(g.sample());
    ++k;
  }
  return k;
}

Supervisor adcs2_supervisor() {
  SupervisorConfig c;
  c.gyro = kAdcs2GyroHealth;
  return Supervisor(c);
}

// No false alarm: 10 000 healthy samples (1000 s) at 5 and 60 °/s with the seed's noise.
TEST(Fdi, HealthyGyroRaisesNoFault) {
  for (double rate : {5.0, 60.0, -0.1}) {
    Supervisor sup = adcs2_supervisor();
    GyroGen g;
    g.rate_dps = rate;
    for (int k = 0; k < 10000; ++k) sup.gyro_sample(g.sample());
    EXPECT_EQ(sup.gyro_failed(), 0) << rate;
    EXPECT_EQ(sup.faults(), 0) << rate;
  }
}

// Frozen analog output on y (ADC noise still there): Stuck after 20 samples (2 s), only y.
TEST(Fdi, StuckGyroAxisLatchesWithin2s) {
  Supervisor sup = adcs2_supervisor();
  GyroGen g;
  for (int k = 0; k < 100; ++k) sup.gyro_sample(g.sample());
  g.frozen[1] = true;
  const int k = samples_until_gyro_fault(sup, g);
  EXPECT_EQ(sup.gyro_failed(), 0x2);
  EXPECT_EQ(sup.gyro_fault(1), SensorFault::Stuck);
  EXPECT_LE(k, 21);  // 20 samples in the ±4-count band (the first one is the reference)
  EXPECT_EQ(sup.faults() & kFaultNoPointingSensors, kFaultNoPointingSensors);
  FdiEvent e{};
  bool seen = false;
  while (sup.events().pop(e)) seen = seen || (e.kind == FdiEventKind::GyroFault && e.unit == 1 && e.detail == static_cast<std::uint8_t>(SensorFault::Stuck));
  EXPECT_TRUE(seen);
}

// Dead z axis (reads fail): Bus after 10 samples (1 s).
TEST(Fdi, DeadGyroAxisLatchesAfter10Samples) {
  Supervisor sup = adcs2_supervisor();
  GyroGen g;
  for (int k = 0; k < 50; ++k) sup.gyro_sample(g.sample());
  for (int k = 0; k < 9; ++k) {
    GyroReading r = g.sample();
    r.read_ok = 0x3;
    sup.gyro_sample(r);
  }
  EXPECT_EQ(sup.gyro_failed(), 0);
  GyroReading r = g.sample();
  r.read_ok = 0x3;
  sup.gyro_sample(r);
  EXPECT_EQ(sup.gyro_failed(), 0x4);
  EXPECT_EQ(sup.gyro_fault(2), SensorFault::Bus);
}

// 2 °/s noise on x (10× the datasheet): Noisy within two 32-sample windows (6.4 s).
TEST(Fdi, NoisyGyroAxisLatchesWithinTwoWindows) {
  Supervisor sup = adcs2_supervisor();
  GyroGen g;
  for (int k = 0; k < 45; ++k) sup.gyro_sample(g.sample());
  g.sigma_dps[0] = 2.0;
  const int k = samples_until_gyro_fault(sup, g);
  EXPECT_EQ(sup.gyro_failed(), 0x1);
  EXPECT_EQ(sup.gyro_fault(0), SensorFault::Noisy);
  EXPECT_LE(k, 64);
}

// Saturation (a rate above the 67 °/s full scale) is not latched, and the clamped output
// (constant counts) does not count as stuck.
TEST(Fdi, SaturatedGyroIsNotLatched) {
  Supervisor sup = adcs2_supervisor();
  GyroGen g;
  for (int k = 0; k < 600; ++k) {
    GyroReading r = g.sample();
    r.saturated = 0x7;
    for (int a = 0; a < 3; ++a) r.counts[a] = 47680;
    sup.gyro_sample(r);
  }
  EXPECT_EQ(sup.gyro_failed(), 0);
  EXPECT_EQ(sup.gyro_saturated_samples(), 1800u);
  for (int k = 0; k < 100; ++k) sup.gyro_sample(g.sample());
  EXPECT_EQ(sup.gyro_failed(), 0);
}

// The DIAGNOSTICS check latches through latch_gyro; reset() (a DIAGNOSTICS re-run) clears it.
TEST(Fdi, LatchGyroFromDiagnosticsAndReset) {
  SupervisorConfig c;
  c.gyro = kAdcs2GyroHealth;
  Supervisor sup(c);
  sup.latch_gyro(0x4, SensorFault::Noisy);
  EXPECT_EQ(sup.gyro_failed(), 0x4);
  EXPECT_EQ(sup.gyro_fault(2), SensorFault::Noisy);
  sup.reset(c);
  EXPECT_EQ(sup.gyro_failed(), 0);
}

}  // namespace
}  // namespace adcs::modes
