// Mode machine vs seed 001 §3.6.1, Table 3.11, Table H.1 and requirement §6.8.
#include "modes/mode_machine.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <algorithm>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

#include "modes/adcs_params.hpp"
#include "modes/param_store.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/modes/fake_eeprom.hpp"

namespace adcs::modes {
namespace {

constexpr std::uint64_t kStep_ms = 100;

struct Harness {
  explicit Harness(ModeConfig c = {}) : m(c) {}
  ModeMachine m;
  ModePersist stored{};
  std::uint64_t t = 0;
  StepInput in{};
  std::vector<Event> log;

  void drain() {
    Event e;
    while (m.events().pop(e)) log.push_back(e);
  }
  // Optional: persistence through the parameter store over an EEPROM fake.
  std::unique_ptr<fakes::FakeEeprom> eeprom;
  std::unique_ptr<ParamStore> store;
  void use_store() { eeprom = std::make_unique<fakes::FakeEeprom>(); }
  void save() {
    if (!m.persist_due()) return;
    if (store) {
      std::uint8_t b[kBootSize];
      encode(m.persist(), b);
      if (store->write(kRecBoot, b, sizeof b) != Status::Ok) return;  // stays due
    }
    stored = m.persist();
    m.persist_written();
  }
  /// A brown-out in the middle of a boot-record write (skip: page writes before the cut).
  void torn_save(std::size_t skip, std::size_t bytes) {
    if (!store) return;
    std::uint8_t b[kBootSize];
    encode(m.persist(), b);
    eeprom->arm_cut(skip, bytes);
    (void)store->write(kRecBoot, b, sizeof b);
  }
  void boot(ResetCause c = ResetCause::PowerOn) {
    if (eeprom) {  // RAM is gone: a new store reads the EEPROM
      eeprom->revive();
      store = std::make_unique<ParamStore>(*eeprom, adcs_record_specs(), kRecCount);
      EXPECT_EQ(store->init(), Status::Ok);
      std::uint8_t b[kBootSize];
      EXPECT_EQ(store->read(kRecBoot, b, sizeof b), Status::Ok);
      stored = decode_boot(b);
    }
    m.power_on(t, c, stored);
    save();
    drain();
  }
  void run_ms(std::uint64_t dur) {
    const std::uint64_t end = t + dur;
    while (t < end) {
      t += kStep_ms;
      in.t_ms = t;
      m.step(in);
      save();
      drain();
    }
  }
  /// Boot, pass diagnostics, stay in IDLE (before the §6.8 timer).
  void to_idle() {
    boot();
    in.diag = DiagResult::Pass;
    run_ms(kStep_ms);
    ASSERT_EQ(m.mode(), Mode::Idle);
  }
  CommandResult cmd(Mode target) {
    CommandResult r = m.request(t, target);
    save();
    drain();
    return r;
  }
  void to(Mode target) {
    to_idle();
    in.rate = {100, true};
    run_ms(kStep_ms);
    switch (target) {
      case Mode::Idle: break;
      case Mode::Standby: ASSERT_TRUE(cmd(Mode::Standby).accepted); break;
      case Mode::Test:
        ASSERT_TRUE(cmd(Mode::Standby).accepted);
        ASSERT_TRUE(cmd(Mode::Test).accepted);
        break;
      case Mode::Detumble: ASSERT_TRUE(cmd(Mode::Detumble).accepted); break;
      case Mode::Pointing:
        ASSERT_TRUE(cmd(Mode::Detumble).accepted);
        ASSERT_TRUE(cmd(Mode::Pointing).accepted);
        break;
      default: FAIL();
    }
    ASSERT_EQ(m.mode(), target);
  }
  const Event& last_transition() const {
    for (auto it = log.rbegin(); it != log.rend(); ++it) {
      if (it->from != it->to) return *it;
    }
    static Event none;
    return none;
  }
};

TEST(ModeActivities, Table3_11) {
  // Seed 001 Table 3.11 (sampling / estimation / control), sensor sets from Table H.9.
  struct Row {
    Mode m;
    bool sample;
    bool estimate;
    Controller c;
  };
  const Row rows[] = {
      {Mode::Off, false, false, Controller::None},
      {Mode::Idle, false, false, Controller::None},
      {Mode::Diagnostics, true, false, Controller::Predetermined},
      {Mode::Standby, true, true, Controller::None},
      {Mode::Test, true, true, Controller::Manual},
      {Mode::Detumble, true, false, Controller::Simple},
      {Mode::Pointing, true, true, Controller::Advanced},
  };
  for (const Row& r : rows) {
    const StateActivities a2 = activities(r.m, Board::Adcs2);
    EXPECT_EQ(a2.sensors != 0, r.sample) << to_string(r.m);
    EXPECT_EQ(a2.estimator == Estimator::Attitude, r.estimate) << to_string(r.m);
    EXPECT_EQ(a2.controller, r.c) << to_string(r.m);
    if (r.m == Mode::Pointing) continue;
    const StateActivities a1 = activities(r.m, Board::Adcs1);
    EXPECT_EQ(a1.sensors != 0, r.sample) << to_string(r.m);
    EXPECT_EQ(a1.estimator, Estimator::None) << "Table 3.11: only ADCS2 estimates attitude";
    EXPECT_EQ(a1.controller, r.c);
    EXPECT_EQ(a1.sensors & ~kSensMagnetometer, 0) << "ADCS1 has only magnetometers";
  }
  EXPECT_EQ(activities(Mode::Detumble, Board::Adcs2).sensors, kSensMagnetometer);  // Table H.9
  EXPECT_EQ(activities(Mode::Standby, Board::Adcs2).sensors, kSensMagnetometer | kSensGyro | kSensSun);
  EXPECT_EQ(activities(Mode::Pointing, Board::Adcs1).controller, Controller::None);
}

TEST(ModeMachine, ValidateConfig) {
  ModeConfig c;
  EXPECT_EQ(validate(c), Status::Ok);
  c.start_delay_s = 29 * 60 + 59;
  EXPECT_EQ(validate(c), Status::OutOfRange);
  c.start_delay_s = 45 * 60 + 1;
  EXPECT_EQ(validate(c), Status::OutOfRange);
  c = {};
  c.omega_hys1_mdps = c.omega_hys2_mdps;
  EXPECT_EQ(validate(c), Status::InvalidArgument);
}

TEST(ModeMachine, BootGoesThroughDiagnosticsToIdle) {
  Harness h;
  h.boot();
  EXPECT_EQ(h.m.mode(), Mode::Diagnostics);
  EXPECT_EQ(h.log.back().cause, Cause::Boot);
  EXPECT_TRUE(h.m.actuators_allowed()) << "predetermined actuation in DIAGNOSTICS";
  h.run_ms(5000);
  EXPECT_EQ(h.m.mode(), Mode::Diagnostics) << "pending result keeps DIAGNOSTICS";
  EXPECT_EQ(h.m.request(h.t, Mode::Standby).reason, Reject::Busy);
  h.in.diag = DiagResult::Pass;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  EXPECT_EQ(h.last_transition().cause, Cause::DiagnosticsPassed);
  EXPECT_FALSE(h.m.actuators_allowed());
  EXPECT_EQ(h.stored.boot_count, 1);
  EXPECT_EQ(h.stored.detumble_started, 0);
}

TEST(ModeMachine, DiagnosticsGuardOffSkipsDiagnostics) {
  ModeConfig c;
  c.diagnostics_enabled = false;  // ADCS2_SET_DIAGNOSTICS_0
  Harness h(c);
  h.boot();
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  EXPECT_EQ(h.last_transition().cause, Cause::DiagnosticsSkipped);
  EXPECT_EQ(h.last_transition().from, Mode::Off);
}

TEST(ModeMachine, DiagnosticsTimeoutProceeds) {
  Harness h;
  h.boot();
  h.run_ms(h.m.config().diag_timeout_ms - kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Diagnostics);
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  EXPECT_EQ(h.last_transition().cause, Cause::DiagnosticsTimeout);
  EXPECT_FALSE(h.m.actuators_prohibited());
}

TEST(ModeMachine, DiagnosticsFailureProhibitsActuatorsExceptTest) {
  Harness h;
  h.boot();
  h.in.diag = DiagResult::FailNoWorkingSet;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  EXPECT_EQ(h.last_transition().cause, Cause::DiagnosticsFailed);
  EXPECT_TRUE(h.m.actuators_prohibited());
  EXPECT_EQ(h.cmd(Mode::Detumble).reason, Reject::ActuatorsProhibited);
  // Timer expiry does not start detumbling; reported once.
  h.run_ms(36ULL * 60 * 1000);
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  int blocked = 0;
  for (const Event& e : h.log) blocked += e.cause == Cause::AutonomousStartBlocked ? 1 : 0;
  EXPECT_EQ(blocked, 1);
  // TEST is allowed to actuate (§3.6.1 DIAGNOSTICS: "unless in TEST state").
  ASSERT_TRUE(h.cmd(Mode::Standby).accepted);
  ASSERT_TRUE(h.cmd(Mode::Test).accepted);
  EXPECT_TRUE(h.m.actuators_allowed());
  // Ground override clears the guard.
  ASSERT_TRUE(h.cmd(Mode::Standby).accepted);
  EXPECT_TRUE(h.m.request_clear_prohibition(h.t).accepted);
  EXPECT_FALSE(h.m.request_clear_prohibition(h.t).accepted);
  EXPECT_TRUE(h.cmd(Mode::Detumble).accepted);
  EXPECT_TRUE(h.m.actuators_allowed());
}

TEST(ModeMachine, DiagnosticsRecoveredIsNotProhibited) {
  Harness h;
  h.boot();
  h.in.diag = DiagResult::Recovered;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.last_transition().cause, Cause::DiagnosticsRecovered);
  EXPECT_FALSE(h.m.actuators_prohibited());
}

TEST(ModeMachine, TelecommandTableH1) {
  // Table H.1: target -> states it is accepted in.
  const Mode states[] = {Mode::Idle, Mode::Standby, Mode::Test, Mode::Detumble, Mode::Pointing};
  auto allowed = [](Mode target, Mode from) {
    switch (target) {
      case Mode::Idle: return from == Mode::Standby;
      case Mode::Detumble: return from == Mode::Idle || from == Mode::Standby || from == Mode::Pointing;
      case Mode::Standby: return from != Mode::Standby;
      case Mode::Test: return from == Mode::Standby;
      case Mode::Pointing: return from == Mode::Detumble;
      default: return false;
    }
  };
  int accepted = 0;
  for (Mode from : states) {
    for (Mode target : states) {
      Harness h;
      h.to(from);
      const CommandResult r = h.cmd(target);
      const bool expect = allowed(target, from);
      EXPECT_EQ(r.accepted, expect) << to_string(from) << " -> " << to_string(target);
      accepted += r.accepted ? 1 : 0;
      if (r.accepted) {
        EXPECT_EQ(h.m.mode(), target);
        EXPECT_EQ(h.last_transition().cause, Cause::Telecommand);
        EXPECT_TRUE(h.last_transition().command);
      } else {
        EXPECT_EQ(h.m.mode(), from);
        EXPECT_EQ(r.reason, target == from ? Reject::SameState : Reject::WrongState);
        EXPECT_EQ(h.log.back().reject, r.reason);
      }
    }
  }
  EXPECT_EQ(accepted, 1 + 3 + 4 + 1 + 1);
  Harness h;
  h.to(Mode::Idle);
  EXPECT_EQ(h.cmd(Mode::Off).reason, Reject::WrongState);
  EXPECT_TRUE(h.m.request_diagnostics(h.t).accepted);
  EXPECT_EQ(h.m.mode(), Mode::Diagnostics);
  EXPECT_EQ(h.m.request_diagnostics(h.t).reason, Reject::Busy);
}

TEST(ModeMachine, PointingGuardHys1) {
  Harness h;
  h.to(Mode::Detumble);
  const std::int32_t hys1 = h.m.config().omega_hys1_mdps;
  h.in.rate = {hys1, true};
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.cmd(Mode::Pointing).reason, Reject::RateAboveThreshold);
  h.in.rate = {hys1, false};
  h.in.detumble_done = false;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.cmd(Mode::Pointing).reason, Reject::RateUnknown);
  h.in.detumble_done = true;
  h.run_ms(kStep_ms);
  EXPECT_TRUE(h.cmd(Mode::Pointing).accepted) << "detumble-done flag substitutes for the rate";
  ASSERT_TRUE(h.cmd(Mode::Detumble).accepted);
  h.in.rate = {hys1 - 1, true};
  h.in.detumble_done = false;
  h.run_ms(kStep_ms);
  EXPECT_TRUE(h.cmd(Mode::Pointing).accepted);

  ModeConfig c1;
  c1.board = Board::Adcs1;
  Harness a1(c1);
  a1.to(Mode::Detumble);
  EXPECT_EQ(a1.cmd(Mode::Pointing).reason, Reject::NotOnThisBoard);
}

TEST(ModeMachine, PointingToDetumbleAboveHys2WithConfirmation) {
  Harness h;
  h.to(Mode::Pointing);
  const ModeConfig& c = h.m.config();
  h.in.rate = {c.omega_hys2_mdps, true};  // at threshold: stays
  h.run_ms(10000);
  EXPECT_EQ(h.m.mode(), Mode::Pointing);
  h.in.rate = {c.omega_hys2_mdps + 1, true};  // spike shorter than confirmation
  h.run_ms(c.tumble_confirm_ms - kStep_ms);
  h.in.rate = {0, true};
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Pointing);
  h.in.rate = {c.omega_hys2_mdps + 1, true};
  h.run_ms(c.tumble_confirm_ms + kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::TumblingInPointing);
  // Invalid rate never triggers.
  Harness g;
  g.to(Mode::Pointing);
  g.in.rate = {100000, false};
  g.run_ms(10000);
  EXPECT_EQ(g.m.mode(), Mode::Pointing);
}

TEST(ModeMachine, TestToDetumbleAboveHys3) {
  Harness h;
  h.to(Mode::Test);
  const ModeConfig& c = h.m.config();
  h.in.rate = {c.omega_hys3_mdps, true};  // above hys2, at hys3: stays in TEST
  h.run_ms(10000);
  EXPECT_EQ(h.m.mode(), Mode::Test);
  h.in.rate = {c.omega_hys3_mdps + 1, true};
  h.run_ms(c.tumble_confirm_ms + kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::TumblingInTest);
}

TEST(ModeMachine, AutoPointingAfterDwellBelowHys1) {
  ModeConfig c;
  c.auto_pointing = true;
  Harness h(c);
  h.to(Mode::Detumble);
  h.in.rate = {c.omega_hys1_mdps - 1, true};
  h.run_ms(c.pointing_dwell_ms - 2 * kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  h.run_ms(3 * kStep_ms);  // first sample below hys1 came one step after the command
  EXPECT_EQ(h.m.mode(), Mode::Pointing);
  EXPECT_EQ(h.last_transition().cause, Cause::Detumbled);
}

TEST(ModeMachine, FaultsSwitchToIdleOrDetumble) {
  for (std::uint8_t f : {std::uint8_t{kFaultNoMagnetometer}, std::uint8_t{kFaultNoActuators}}) {
    for (Mode from : {Mode::Standby, Mode::Detumble, Mode::Pointing}) {
      Harness h;
      h.to(from);
      h.in.faults = f;
      h.run_ms(kStep_ms);
      EXPECT_EQ(h.m.mode(), Mode::Idle) << to_string(from);
      EXPECT_EQ(h.last_transition().cause, Cause::FaultNoWorkingSet);
      EXPECT_TRUE(h.m.actuators_prohibited());
      EXPECT_FALSE(h.m.actuators_allowed());
    }
  }
  Harness h;
  h.to(Mode::Pointing);
  h.in.faults = kFaultNoPointingSensors;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::PointingSensorsLost);
}

TEST(ModeMachine, IdleLowPowerAndWake) {
  Harness h;
  h.to_idle();
  const std::uint64_t lp_ms = h.m.config().idle_low_power_s * 1000ULL;
  h.run_ms(lp_ms - 2 * kStep_ms);
  EXPECT_FALSE(h.m.low_power());
  h.run_ms(2 * kStep_ms);
  EXPECT_TRUE(h.m.low_power());
  EXPECT_EQ(h.log.back().cause, Cause::LowPower);
  EXPECT_EQ(h.cmd(Mode::Idle).reason, Reject::SameState);
  EXPECT_FALSE(h.m.low_power());
  bool woke = false;
  for (const Event& e : h.log) woke = woke || e.cause == Cause::Wake;
  EXPECT_TRUE(woke);
}

TEST(ModeMachine, AutonomousStartOnFirstBoot) {
  Harness h;
  h.to_idle();
  const std::uint64_t delay_ms = h.m.config().start_delay_s * 1000ULL;
  h.run_ms(delay_ms - h.t - kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  h.run_ms(1000);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::AutonomousStart);
  EXPECT_NEAR(static_cast<double>(h.last_transition().t_ms), static_cast<double>(delay_ms), 1000.0);
  EXPECT_EQ(h.stored.detumble_started, 1);
  EXPECT_TRUE(h.m.actuators_allowed());
}

TEST(ModeMachine, StartTimerAlsoFiresFromStandby) {
  Harness h;
  h.to(Mode::Standby);
  h.run_ms(h.m.config().start_delay_s * 1000ULL);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
}

TEST(ModeMachine, ResetDuringWaitResumesTimer) {
  Harness h;
  h.to_idle();
  h.run_ms(10ULL * 60 * 1000 + 5500);  // 10 min 5.5 s powered, then a brown-out
  const std::uint32_t saved = h.stored.boot_elapsed_s;
  EXPECT_GE(saved, 600U);
  EXPECT_LE(600U + 5U - saved, h.m.config().persist_period_s);
  h.t = 0;  // new boot: time since boot restarts
  h.boot(ResetCause::Brownout);
  EXPECT_EQ(h.stored.boot_count, 2);
  EXPECT_EQ(h.stored.last_reset_cause, static_cast<std::uint8_t>(ResetCause::Brownout));
  h.in.diag = DiagResult::Pass;
  const std::uint64_t remain_ms = (h.m.config().start_delay_s - saved) * 1000ULL;
  h.run_ms(remain_ms - kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  h.run_ms(2 * kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::AutonomousStart);
}

TEST(ModeMachine, LaterBootsGoStraightToDetumble) {
  Harness h;
  h.to_idle();
  ASSERT_TRUE(h.cmd(Mode::Detumble).accepted);  // commanded start also counts
  EXPECT_EQ(h.stored.detumble_started, 1);
  h.run_ms(400ULL * 1000);
  h.t = 0;
  h.in.diag = DiagResult::Pending;
  h.boot(ResetCause::Watchdog);
  EXPECT_EQ(h.m.mode(), Mode::Diagnostics);
  h.in.diag = DiagResult::Pass;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::ResumeDetumble);
  EXPECT_EQ(h.last_transition().from, Mode::Diagnostics);
}

TEST(ModeMachine, ResetStormHoldsIdleThenReleases) {
  Harness h;
  h.to_idle();
  ASSERT_TRUE(h.cmd(Mode::Detumble).accepted);
  h.run_ms(400ULL * 1000);
  const std::uint8_t n = h.m.config().storm_resets;
  for (std::uint8_t k = 1; k <= n; ++k) {
    h.t = 0;
    h.in.diag = DiagResult::Pending;
    h.boot(ResetCause::Watchdog);
    h.in.diag = DiagResult::Pass;
    h.run_ms(30ULL * 1000);  // short boot
    EXPECT_EQ(h.stored.short_boot_streak, k - 1);
    if (k < n) {
      EXPECT_EQ(h.m.mode(), Mode::Detumble);
    }
  }
  h.t = 0;
  h.in.diag = DiagResult::Pending;
  h.boot(ResetCause::Watchdog);
  h.in.diag = DiagResult::Pass;
  h.run_ms(kStep_ms);
  EXPECT_EQ(h.stored.short_boot_streak, n);
  EXPECT_TRUE(h.m.storm_hold());
  EXPECT_EQ(h.m.mode(), Mode::Idle);
  EXPECT_EQ(h.last_transition().cause, Cause::ResetStorm);
  EXPECT_FALSE(h.m.actuators_allowed());
  h.run_ms(h.m.config().storm_hold_s * 1000ULL);
  EXPECT_FALSE(h.m.storm_hold());
  EXPECT_EQ(h.m.mode(), Mode::Detumble);
  EXPECT_EQ(h.last_transition().cause, Cause::StormHoldExpired);
  EXPECT_EQ(h.stored.short_boot_streak, 0);
}

TEST(ModeMachine, CommandedPowerOffIsNotAShortBoot) {
  Harness h;
  h.to_idle();
  h.run_ms(20ULL * 1000);
  h.m.power_off(h.t);
  h.save();
  EXPECT_EQ(h.m.mode(), Mode::Off);
  h.t = 0;
  h.boot();
  EXPECT_EQ(h.stored.short_boot_streak, 0);
  EXPECT_EQ(h.stored.boot_elapsed_s, 20U) << "power_off persists the exact elapsed time";
}

// Reset-storm policy (docs/MODES.md): 2·storm_resets reboots, each 30 s after the last one (all
// inside storm_min_uptime_s): recorded as commanded before the reset -> never a short boot,
// reported as ResetCause::Commanded, no hold; the same number of watchdog resets -> hold after
// storm_resets of them. Through the parameter store (the record is what the next boot reads).
TEST(ModeMachine, CommandedRebootsAreNotShortBootsWatchdogResetsAre) {
  for (const bool commanded : {true, false}) {
    Harness h;
    h.use_store();
    h.in.diag = DiagResult::Pass;
    h.boot();
    h.run_ms(kStep_ms);
    ASSERT_TRUE(h.cmd(Mode::Detumble).accepted);
    h.run_ms(400ULL * 1000);  // a long first boot
    const int n = 2 * h.m.config().storm_resets;
    int held_at = 0;
    for (int k = 1; k <= n && held_at == 0; ++k) {
      if (commanded) {
        h.m.prepare_commanded_reset(h.t);
        EXPECT_TRUE(h.m.persist_due());
        h.save();
        ASSERT_FALSE(h.m.persist_due()) << "recorded before the reset";
      }
      h.t = 0;
      h.in.diag = DiagResult::Pending;
      h.boot(commanded ? ResetCause::Software : ResetCause::Watchdog);
      EXPECT_EQ(h.stored.last_reset_cause,
                static_cast<std::uint8_t>(commanded ? ResetCause::Commanded : ResetCause::Watchdog));
      EXPECT_EQ(h.stored.commanded_reset, 0) << "consumed at power-on";
      h.in.diag = DiagResult::Pass;
      h.run_ms(30ULL * 1000);  // each boot is short
      if (h.m.storm_hold()) held_at = k;
    }
    if (commanded) {
      EXPECT_EQ(held_at, 0) << n << " commanded reboots 30 s apart";
      EXPECT_EQ(h.stored.short_boot_streak, 0);
      EXPECT_EQ(h.m.mode(), Mode::Detumble);
    } else {
      EXPECT_EQ(held_at, h.m.config().storm_resets + 1) << "hold on the boot after storm_resets short ones";
      EXPECT_EQ(h.m.mode(), Mode::Idle);
      EXPECT_FALSE(h.m.actuators_allowed());
    }
  }
}

// A commanded reset recorded, but the hardware then reports a watchdog (the MCU hung on the
// way) or a brown-out: believed uncommanded, counted as a short boot.
TEST(ModeMachine, RecordedCommandIsOverruledByWatchdogOrBrownout) {
  for (const ResetCause hw : {ResetCause::Watchdog, ResetCause::Brownout}) {
    Harness h;
    h.in.diag = DiagResult::Pass;
    h.boot();
    h.run_ms(30ULL * 1000);
    h.m.prepare_commanded_reset(h.t);
    h.save();
    h.t = 0;
    h.boot(hw);
    EXPECT_EQ(h.stored.last_reset_cause, static_cast<std::uint8_t>(hw));
    EXPECT_EQ(h.stored.short_boot_streak, 1);
  }
}

TEST(EventQueue, BoundedDropsOldest) {
  EventQueue<int, 4> q;
  for (int i = 0; i < 10; ++i) q.push(i);
  EXPECT_EQ(q.size(), 4U);
  EXPECT_EQ(q.dropped(), 6U);
  int v = -1;
  for (int want = 6; want < 10; ++want) {
    ASSERT_TRUE(q.pop(v));
    EXPECT_EQ(v, want);
  }
  EXPECT_FALSE(q.pop(v));
}

TEST(ModeMachine, CausesHaveText) {
  for (int c = 0; c <= static_cast<int>(Cause::DiagnosticsRetry); ++c) {
    EXPECT_STRNE(to_string(static_cast<Cause>(c)), "?");
  }
  for (int r = 0; r <= static_cast<int>(Reject::SameState); ++r) {
    EXPECT_STRNE(to_string(static_cast<Reject>(r)), "?");
  }
}

// §6.8 acceptance: random resets/brown-outs (up to two, off for 0.1..120 s) and transient
// sensor dropouts (<= 10 s) during the wait; DETUMBLE must start within [30, 45] min of real
// time after the first power-on; after a later reset, DETUMBLE resumes within 60 s.
void randomized_autostart(bool with_store) {
  const int runs = test::scaled(10, 100);
  int in_window = 0;
  double min_start_s = 1e9, max_start_s = 0, max_resume_s = 0;
  for (int run = 0; run < runs; ++run) {
    std::mt19937_64 rng(1000U + static_cast<unsigned>(run));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Harness h;
    if (with_store) h.use_store();
    std::uint64_t real_ms = 0;
    const int resets = static_cast<int>(rng() % 3);
    std::vector<std::uint64_t> reset_at;
    for (int k = 0; k < resets; ++k) reset_at.push_back(static_cast<std::uint64_t>(u(rng) * 2700e3));
    std::sort(reset_at.begin(), reset_at.end());
    std::size_t next_reset = 0;
    std::uint64_t drop_from = 0, drop_to = 0;
    std::uint64_t diag_ready_ms = 0;
    std::uint64_t start_real_ms = 0;
    bool started = false;
    auto do_boot = [&](ResetCause c) {
      h.t = 0;
      h.in.diag = DiagResult::Pending;
      h.boot(c);
      diag_ready_ms = 1000 + static_cast<std::uint64_t>(u(rng) * 14000.0);  // 1..15 s
    };
    do_boot(ResetCause::PowerOn);
    while (!started && real_ms < 3600ULL * 1000) {
      if (next_reset < reset_at.size() && real_ms >= reset_at[next_reset]) {
        ++next_reset;
        if (u(rng) < 0.5) h.torn_save(rng() % 3, rng() % 27);  // cut during a boot-record write
        real_ms += 100 + static_cast<std::uint64_t>(u(rng) * 119900.0);  // unpowered
        do_boot(u(rng) < 0.5 ? ResetCause::Brownout : ResetCause::Watchdog);
      }
      if (real_ms >= drop_to && u(rng) < 1e-3) {  // new dropout, <= 10 s
        drop_from = real_ms;
        drop_to = real_ms + static_cast<std::uint64_t>(u(rng) * 10000.0);
      }
      const bool dropout = real_ms >= drop_from && real_ms < drop_to;
      h.in.rate = {dropout ? 0 : 5000, !dropout};
      h.in.diag = (!dropout && h.t >= diag_ready_ms) ? DiagResult::Pass : DiagResult::Pending;
      h.t += kStep_ms;
      real_ms += kStep_ms;
      h.in.t_ms = h.t;
      h.m.step(h.in);
      h.save();
      h.drain();
      if (h.m.mode() == Mode::Detumble) {
        started = true;
        start_real_ms = real_ms;
      }
    }
    ASSERT_TRUE(started) << "run " << run;
    const double s = static_cast<double>(start_real_ms) / 1000.0;
    min_start_s = std::min(min_start_s, s);
    max_start_s = std::max(max_start_s, s);
    if (s >= 1800.0 && s <= 2700.0) ++in_window;
    EXPECT_GE(s, 1800.0) << "run " << run;
    EXPECT_LE(s, 2700.0) << "run " << run;

    // A later reset: DETUMBLE must be back within 60 s of power-on.
    h.run_ms(static_cast<std::uint64_t>(u(rng) * 600e3) + kStep_ms);
    do_boot(ResetCause::Watchdog);
    std::uint64_t back_ms = 0;
    while (h.m.mode() != Mode::Detumble && h.t < 120000) {
      const bool dropout = h.t < 10000 && run % 2 == 0;
      h.in.diag = (!dropout && h.t >= diag_ready_ms) ? DiagResult::Pass : DiagResult::Pending;
      h.run_ms(kStep_ms);
      back_ms = h.t;
    }
    EXPECT_EQ(h.m.mode(), Mode::Detumble);
    EXPECT_LE(back_ms, 60000U);
    max_resume_s = std::max(max_resume_s, static_cast<double>(back_ms) / 1000.0);
  }
  const double pct = 100.0 * in_window / runs;
  std::printf("autostart: %d runs, start %.1f..%.1f s after first power-on, resume max %.1f s\n", runs,
              min_start_s, max_start_s, max_resume_s);
  test::report(with_store ? "F.modes.autostart_in_30_45min_store" : "F.modes.autostart_in_30_45min", pct, "%",
               "100 %", pct == 100.0);
  test::report(with_store ? "F.modes.resume_after_reset_max_store" : "F.modes.resume_after_reset_max",
               max_resume_s, "s", "<= 60 s", max_resume_s <= 60.0);
}

TEST(ModeMachine, RandomizedAutonomousStart) { randomized_autostart(false); }

// Same, persisted through the parameter store over the EEPROM fake, half of the resets
// tearing a boot-record write.
TEST(ModeMachine, RandomizedAutonomousStartThroughStore) { randomized_autostart(true); }

}  // namespace
}  // namespace adcs::modes
