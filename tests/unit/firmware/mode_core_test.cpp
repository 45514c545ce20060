// The board mode core (firmware/common/mode_core.hpp) with synthetic magnetometer samples:
// cold boot OFF -> DIAGNOSTICS -> IDLE -> DETUMBLE at the §6.8 start delay (seed 001 §6.8:
// 30..45 min; parameter default 2100 s, modes/adcs_params.hpp), Table 3.11 decisions per mode,
// persistence through the NVM across a re-constructed core (= a reset), the resume after
// detumbling has started (§3.6.1 DETUMBLE), diagnostics failure -> actuators prohibited and
// the retry policy, the reset-storm hold (docs/MODES.md policy: 3 short boots), bench start.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "firmware/common/mode_core.hpp"

namespace {

using adcs::TimeUs;
using adcs::fw::ModeCore;
using adcs::fw::ModeHardware;
using adcs::fw::StartMode;
using adcs::modes::Mode;

constexpr TimeUs kPeriod = 100000;            // [us] control period
constexpr double kStartDelay_s = 2100.0;      // ConfigParams default start_delay_s

/// A board's worth of core + persistent NVM; samples: a field of ~36 uT rotating at 2 deg/s
/// with a ±1 count dither, so no detector fires on a healthy unit.
struct Rig {
  adcs::fw::RamNvm nvm;  // survives the core: the board's EEPROM
  std::unique_ptr<ModeCore> core;
  TimeUs t = 0;
  bool unit_ok[2] = {true, true};
  std::uint32_t k = 0;
  adcs::modes::Board board = adcs::modes::Board::Adcs1;

  void boot(adcs::modes::ResetCause cause, StartMode start = StartMode::Boot) {
    ModeHardware mh;
    mh.nvm = &nvm;
    mh.reset_cause = cause;
    mh.start = start;
    core = std::make_unique<ModeCore>(board, mh);
    ASSERT_EQ(core->init(t), adcs::Status::Ok);
  }
  adcs::drivers::MagCounts sample(int unit) {
    adcs::drivers::MagCounts m;
    const double a = 2.0 * 3.14159265358979 / 180.0 * static_cast<double>(t) * 1e-6;
    const int d = static_cast<int>((k * 7U + static_cast<unsigned>(unit) * 3U) % 3U) - 1;
    m.b_B[0] = static_cast<std::int32_t>(std::lround(200.0 * std::cos(a))) + d;
    m.b_B[1] = static_cast<std::int32_t>(std::lround(200.0 * std::sin(a))) - d;
    m.b_B[2] = 300 + d;
    m.t_us = t;
    m.valid = unit_ok[unit];
    m.error = unit_ok[unit] ? adcs::drivers::MagError::kNone : adcs::drivers::MagError::kIo;
    return m;
  }
  /// One control period as the applications run it.
  void period() {
    const adcs::fw::ModeDecision d = core->decide();
    if (d.sample_mag) core->mag_samples(sample(0), sample(1), 100);
    core->step(t, false, {});
    if (t % 1000000 == 50000 || (t / kPeriod) % 10 == 0) core->housekeeping(t);
    t += kPeriod;
    ++k;
  }
  /// Runs until `mode` (or until t_end); returns the time [s] it was entered, < 0 if not.
  double run_until(Mode mode, double t_end_s) {
    while (static_cast<double>(t) * 1e-6 < t_end_s) {
      period();
      if (core->mode() == mode) return static_cast<double>(t - kPeriod) * 1e-6;
    }
    return -1.0;
  }
};

TEST(ModeCore, ColdBootWaitsInIdleThenStartsDetumbleAtTheStartDelay) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn);
  EXPECT_EQ(r.core->mode(), Mode::Diagnostics);
  EXPECT_TRUE(r.core->decide().sample_mag);
  EXPECT_FALSE(r.core->decide().detumble);
  const double idle_s = r.run_until(Mode::Idle, 30.0);
  // 30 sample periods after the first (unrequested) one: leaves at 3.0..3.1 s.
  EXPECT_NEAR(idle_s, 3.0, 0.11);
  const adcs::fw::ModeDecision d = r.core->decide();  // Table 3.11 IDLE: nothing
  EXPECT_FALSE(d.sample_mag);
  EXPECT_FALSE(d.detumble);
  EXPECT_FALSE(d.actuators_allowed);
  const double start_s = r.run_until(Mode::Detumble, 3000.0);
  EXPECT_NEAR(start_s, kStartDelay_s, 0.11);
  EXPECT_TRUE(r.core->decide().detumble);
  EXPECT_TRUE(r.core->decide().sample_mag);
  EXPECT_EQ(r.core->decide().controller, adcs::modes::Controller::Simple);
  EXPECT_EQ(r.core->persist().boot_count, 1U);
  // The log holds boot, diagnostics passed, autonomous start (in that order).
  adcs::fw::ModeLogEntry e;
  int transitions = 0;
  adcs::modes::Cause last = adcs::modes::Cause::Boot;
  while (r.core->log().pop(e)) {
    if (!e.fdi && e.mode.from != e.mode.to) {
      ++transitions;
      last = e.mode.cause;
    }
  }
  EXPECT_EQ(transitions, 3);
  EXPECT_EQ(last, adcs::modes::Cause::AutonomousStart);
}

TEST(ModeCore, ResetDuringTheWaitResumesThePersistedTimerAndLaterBootsResumeDetumble) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn);
  ASSERT_LT(r.run_until(Mode::Detumble, 1000.0), 0.0);  // still waiting at 1000 s
  r.t += 60000000;                                        // 60 s without power
  r.boot(adcs::modes::ResetCause::Brownout);
  EXPECT_EQ(r.core->persist().boot_count, 2U);
  EXPECT_EQ(r.core->persist().last_reset_cause, static_cast<std::uint8_t>(adcs::modes::ResetCause::Brownout));
  const double start_s = r.run_until(Mode::Detumble, 3000.0);
  // Powered time 2100 s: 60 s off plus at most one persist period (10 s) lost.
  EXPECT_GE(start_s, kStartDelay_s + 60.0);
  EXPECT_LE(start_s, kStartDelay_s + 60.0 + 10.0 + 0.2);
  // A reset after detumbling started: DIAGNOSTICS -> DETUMBLE (ResumeDetumble) in ~3 s.
  r.t += 5000000;
  const TimeUs on = r.t;
  r.boot(adcs::modes::ResetCause::Watchdog);
  const double resume_s = r.run_until(Mode::Detumble, static_cast<double>(on) * 1e-6 + 60.0);
  ASSERT_GE(resume_s, 0.0);
  EXPECT_LE(resume_s - static_cast<double>(on) * 1e-6, 3.2);
}

TEST(ModeCore, DiagnosticsFailureProhibitsActuatorsAndIsRetriedWhenDetumblingIsDue) {
  Rig r;
  r.unit_ok[0] = r.unit_ok[1] = false;  // both magnetometers silent through the first check
  r.boot(adcs::modes::ResetCause::PowerOn);
  ASSERT_GE(r.run_until(Mode::Idle, 30.0), 0.0);
  EXPECT_TRUE(r.core->machine().actuators_prohibited());
  EXPECT_GE(r.core->counters().faults_detected, 2U);
  r.unit_ok[0] = r.unit_ok[1] = true;  // transient: the units recover during the wait
  // At the start delay the start is blocked; the core re-runs DIAGNOSTICS, which passes.
  const double start_s = r.run_until(Mode::Detumble, 3000.0);
  EXPECT_NEAR(start_s, kStartDelay_s + 3.0, 0.25);
  EXPECT_EQ(r.core->counters().diag_retries, 1U);
  EXPECT_FALSE(r.core->machine().actuators_prohibited());
}

TEST(ModeCore, PermanentFailureEndsInIdleAfterTheRetries) {
  Rig r;
  r.unit_ok[0] = r.unit_ok[1] = false;
  r.boot(adcs::modes::ResetCause::PowerOn);
  EXPECT_LT(r.run_until(Mode::Detumble, kStartDelay_s + 400.0), 0.0);
  EXPECT_EQ(r.core->mode(), Mode::Idle);
  EXPECT_EQ(r.core->counters().diag_retries, ModeCore::kDiagRetries);
  EXPECT_FALSE(r.core->decide().actuators_allowed);
}

TEST(ModeCore, OneDeadUnitIsRecoveredAndDroppedFromTheVote) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn, StartMode::Boot);
  r.run_until(Mode::Idle, 30.0);
  // Jump to the start delay (uptime counts from power-on), detumble, then unit 0 dies.
  r.t = static_cast<TimeUs>(kStartDelay_s * 1e6);
  ASSERT_GE(r.run_until(Mode::Detumble, kStartDelay_s + 10.0), 0.0);
  r.unit_ok[0] = false;
  const TimeUs t_fail = r.t;
  while (r.core->supervisor().active_mag() == 0 && r.t < t_fail + 20000000) r.period();
  EXPECT_EQ(r.core->supervisor().active_mag(), 1);
  EXPECT_LE(static_cast<double>(r.t - t_fail) * 1e-6, 10.0);  // issue F: detected within 10 s
  EXPECT_EQ(r.core->decide().mag_unit_mask, 0x2);
  EXPECT_EQ(r.core->mode(), Mode::Detumble);                  // detumbling continues
}

// ADCS2: the sensor checks' result (SensorDiag -> sensor_diag) goes into the verdict (Recovered),
// the result table (diag_report, telemetry diag_*) and the supervisor (gyro axis latched).
TEST(ModeCore, Adcs2SensorDiagnosticsResultIsTabledAndLatchesTheGyro) {
  Rig r;
  r.board = adcs::modes::Board::Adcs2;
  r.boot(adcs::modes::ResetCause::PowerOn, StartMode::Boot);
  EXPECT_EQ(r.core->diag_report().result, 0);
  for (int k = 0; k < 10; ++k) r.period();
  adcs::fw::SensorDiagResult s{};
  s.gyro = adcs::fw::kDiagGyroRan | (1U << 9);  // x stuck
  s.sun = adcs::fw::kDiagSunRan;
  s.gyro_fault[0] = adcs::modes::SensorFault::Stuck;
  r.core->sensor_diag(s);
  const double idle_s = r.run_until(Mode::Idle, 30.0);
  EXPECT_NEAR(idle_s, 3.0, 0.11);
  const adcs::fw::DiagReport& d = r.core->diag_report();
  EXPECT_EQ(d.result, static_cast<std::uint8_t>(adcs::modes::DiagResult::Recovered));
  EXPECT_EQ(d.t_s, 3U);
  EXPECT_EQ(d.mag, 0);
  EXPECT_EQ(d.gyro, adcs::fw::kDiagGyroRan | (1U << 9));
  EXPECT_EQ(d.sun, adcs::fw::kDiagSunRan);
  EXPECT_EQ(r.core->supervisor().gyro_failed(), 0x1);
  EXPECT_EQ(r.core->supervisor().faults() & adcs::modes::kFaultNoPointingSensors, adcs::modes::kFaultNoPointingSensors);
  EXPECT_FALSE(r.core->machine().actuators_prohibited());  // the magnetometers and coils work
  // Outside DIAGNOSTICS a result is ignored.
  r.core->sensor_diag(adcs::fw::SensorDiagResult{});
  EXPECT_EQ(r.core->diag_report().gyro, adcs::fw::kDiagGyroRan | (1U << 9));
}

TEST(ModeCore, ThreeShortBootsHoldIdleWithActuatorsOff) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn);
  ASSERT_GE(r.run_until(Mode::Detumble, kStartDelay_s + 10.0), 0.0);  // a long first boot
  for (int i = 0; i < 4; ++i) {  // then four boots of 20 s: boots 3, 4, 5 follow short ones
    r.t += 1000000;
    r.boot(adcs::modes::ResetCause::Brownout);
    EXPECT_EQ(r.core->machine().storm_hold(), i == 3) << i;
    r.run_until(Mode::Off, static_cast<double>(r.t) * 1e-6 + 20.0);
  }
  EXPECT_EQ(r.core->mode(), Mode::Idle);  // DIAGNOSTICS -> IDLE (ResetStorm), not DETUMBLE
  EXPECT_FALSE(r.core->decide().actuators_allowed);
}

TEST(ModeCore, BenchStartIsInDetumbleFromTheFirstPeriodAndFdiOnlyObserves) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn, StartMode::Detumble);
  EXPECT_EQ(r.core->mode(), Mode::Detumble);
  EXPECT_TRUE(r.core->decide().detumble);
  r.unit_ok[0] = r.unit_ok[1] = false;
  r.run_until(Mode::Idle, 5.0);
  EXPECT_EQ(r.core->mode(), Mode::Detumble);
  EXPECT_GE(r.core->counters().faults_detected, 2U);
  EXPECT_EQ(r.core->decide().mag_unit_mask, 0x3);
}

TEST(ModeCore, TelecommandApiReturnsTheMachinesReasons) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn);
  const adcs::modes::CommandResult busy = r.core->request(r.t, Mode::Detumble);
  EXPECT_FALSE(busy.accepted);
  EXPECT_EQ(busy.reason, adcs::modes::Reject::Busy);
  r.run_until(Mode::Idle, 30.0);
  const adcs::modes::CommandResult p = r.core->request(r.t, Mode::Pointing);
  EXPECT_EQ(p.reason, adcs::modes::Reject::NotOnThisBoard);
  const adcs::modes::CommandResult d = r.core->request(r.t, Mode::Detumble);  // IDLE -> DETUMBLE (Table H.1)
  EXPECT_TRUE(d.accepted);
  EXPECT_EQ(r.core->mode(), Mode::Detumble);
  EXPECT_GE(r.core->counters().commands_rejected, 2U);
}

// TEST (Table 3.11 controller Manual, Table H.2 test_sequence): a 2-step sequence written to
// the store drives its dipoles for exactly its durations at 10 Hz, then coils off, TEST held.
TEST(ModeCore, TestModeRunsTheStoredSequenceThenTurnsTheCoilsOff) {
  Rig r;
  r.boot(adcs::modes::ResetCause::PowerOn, StartMode::Detumble);
  adcs::modes::TestSequence q{};
  q.steps[0] = {{127, 0, -64}, 2};  // 2 s: +full scale x, -64/127 z
  q.steps[1] = {{0, 50, 0}, 1};     // 1 s
  std::uint8_t b[adcs::modes::kTestSeqSize];
  adcs::modes::encode(q, b);
  ASSERT_EQ(r.core->store().write(adcs::modes::kRecTestSeq, b, sizeof b), adcs::Status::Ok);
  ASSERT_TRUE(r.core->request(r.t, Mode::Standby).accepted);
  EXPECT_FALSE(r.core->decide().test_drive);  // STANDBY: controller None
  ASSERT_TRUE(r.core->request(r.t, Mode::Test).accepted);
  int first = 0, second = 0, after = 0, other = 0;
  for (int p = 0; p < 50; ++p) {
    const adcs::fw::ModeDecision d = r.core->decide();
    EXPECT_EQ(d.controller, adcs::modes::Controller::Manual);
    EXPECT_FALSE(d.detumble);
    const bool s0 = d.test_drive && d.test_m_B[0] == 127 && d.test_m_B[1] == 0 && d.test_m_B[2] == -64;
    const bool s1 = d.test_drive && d.test_m_B[0] == 0 && d.test_m_B[1] == 50 && d.test_m_B[2] == 0;
    if (p < 20 && s0) ++first;
    else if (p >= 20 && p < 30 && s1) ++second;
    else if (p >= 30 && !d.test_drive) ++after;
    else ++other;
    r.period();
  }
  EXPECT_EQ(first, 20);   // 2 s at 10 Hz
  EXPECT_EQ(second, 10);  // 1 s
  EXPECT_EQ(after, 20);   // sequence over: nothing driven
  EXPECT_EQ(other, 0);
  EXPECT_EQ(r.core->mode(), Mode::Test);  // no rate on ADCS1: the omega_hys3 guard does not fire
  // A re-entry restarts the sequence from its first step.
  ASSERT_TRUE(r.core->request(r.t, Mode::Standby).accepted);
  ASSERT_TRUE(r.core->request(r.t, Mode::Test).accepted);
  EXPECT_TRUE(r.core->decide().test_drive);
  EXPECT_EQ(r.core->decide().test_m_B[0], 127);
}

// IDLE (Table 3.11: no sensor, estimator or controller): nothing sampled, estimated or
// driven on ADCS2 either; idle_low_power_s (600 s default) after IDLE entry without telecommands the
// decision carries low_power, and a command clears it.
TEST(ModeCore, IdleSamplesNothingAndGoesLowPowerAfterTheIdleTimeout) {
  Rig r;
  r.board = adcs::modes::Board::Adcs2;
  r.boot(adcs::modes::ResetCause::PowerOn);
  const double t_idle = r.run_until(Mode::Idle, 30.0);
  ASSERT_GE(t_idle, 0.0);
  const adcs::fw::ModeDecision d = r.core->decide();
  EXPECT_FALSE(d.sample_mag);
  EXPECT_FALSE(d.estimate);
  EXPECT_FALSE(d.detumble);
  EXPECT_FALSE(d.test_drive);
  EXPECT_EQ(d.controller, adcs::modes::Controller::None);
  EXPECT_FALSE(d.low_power);
  const double t_low = [&] {
    while (r.t < 700000000) {
      r.period();
      if (r.core->decide().low_power) return static_cast<double>(r.t - kPeriod) * 1e-6;
    }
    return -1.0;
  }();
  EXPECT_NEAR(t_low - t_idle, 600.0, 0.15);  // ModeConfig::idle_low_power_s from IDLE entry
  EXPECT_EQ(r.core->mode(), Mode::Idle);
  EXPECT_FALSE(r.core->decide().sample_mag);
  ASSERT_TRUE(r.core->request(r.t, Mode::Standby).accepted);
  EXPECT_FALSE(r.core->decide().low_power);
  EXPECT_TRUE(r.core->decide().sample_mag);  // STANDBY samples again
  EXPECT_TRUE(r.core->decide().estimate);
}

}  // namespace
