// The supervisor's coil working set applied to the outputs (issue F deliverable 5; seed 001
// §3.6.3, Table H.1 ADCS2_EN/DIS_DRIVER, Table H.2 drivers_enabled / magnetorquer_set):
//  * Supervisor: preferred drivers = drivers_enabled within the selected set, minus latched
//    faults; an axis left without one gets the next healthy driver (other half, then iron);
//    ground enable forces a driver in, ground disable keeps it out;
//  * ModeCore::driver_override -> ModeDecision::coil_driver_mask, kept across a DIAGNOSTICS
//    re-run;
//  * Adcs1App: the enables really driven in the on-time follow the mask, and an axis carried
//    by its iron-core coil gets the iron-core voltage of Eq. 7.12 (Table 3.10 coil).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdint>

#include "firmware/adcs1/adcs1_app.hpp"
#include "firmware/common/mode_core.hpp"
#include "hal/nvm.hpp"
#include "modes/fdi.hpp"
#include "tests/unit/drivers/fake_board.hpp"

namespace {

using adcs::TimeUs;
using adcs::modes::CoilFault;
using adcs::modes::CoilTrial;
using adcs::modes::Supervisor;
using adcs::modes::SupervisorConfig;

void fail_coil(Supervisor& s, int driver) {
  const CoilTrial t{{2000, 0, 0}, {0, 0, 0}, false, 0};
  for (int i = 0; i < 3; ++i) s.coil_trial(driver, t);
}

TEST(CoilMask, PreferredDriversThenSubstitutesPerAxis) {
  SupervisorConfig c;
  c.drivers_enabled = 0x03F;  // both air-core halves
  Supervisor s(c);
  EXPECT_EQ(s.driver_mask(), 0x03F);
  fail_coil(s, 0);
  EXPECT_EQ(s.coil_fault(0), CoilFault::NoField);
  EXPECT_EQ(s.driver_mask(), 0x03E) << "X keeps its second half, no substitute needed";
  EXPECT_EQ(s.failed_drivers(), 0x001);
  s.set_drivers_enabled(0x007);  // Table H.2 default: drivers 1-3
  EXPECT_EQ(s.driver_mask(), 0x00E) << "X: driver 4 substitutes the failed driver 1";
  fail_coil(s, 3);
  EXPECT_EQ(s.driver_mask(), 0x046) << "X: iron core (driver 7)";
  s.ground_disable(6);
  EXPECT_EQ(s.driver_mask(), 0x006) << "X has no driver left";
  EXPECT_NE(s.faults() & adcs::modes::kFaultNoActuators, 0);
  s.ground_enable(0);  // the ground wins: driver 1 back, latch cleared
  EXPECT_EQ(s.driver_mask(), 0x007);
  EXPECT_EQ(s.coil_fault(0), CoilFault::None);
  fail_coil(s, 0);
  EXPECT_EQ(s.driver_mask(), 0x007) << "a ground-enabled driver stays in after a fresh latch";
}

TEST(CoilMask, IronSetIgnoresAirPreferences) {
  SupervisorConfig c;
  c.drivers_enabled = 0x007;
  c.magnetorquer_set = 2;  // ADCS2_USE_MAGNETORQUER_SET_2
  Supervisor s(c);
  EXPECT_EQ(s.driver_mask(), 0x1C0);
  fail_coil(s, 7);
  EXPECT_EQ(s.driver_mask(), 0x142) << "Y: air-core driver 2 after the iron one";
}

TEST(CoilMask, ModeCoreOverrideSurvivesADiagnosticsRerun) {
  adcs::fw::ModeHardware mh;
  mh.start = adcs::fw::StartMode::Detumble;
  adcs::fw::ModeCore core(adcs::modes::Board::Adcs1, mh);
  ASSERT_EQ(core.init(0), adcs::Status::Ok);
  EXPECT_EQ(core.decide().coil_driver_mask, 0x007);
  core.driver_override(1, false);  // ADCS2_DIS_DRIVER 1
  EXPECT_EQ(core.decide().coil_driver_mask, 0x00E);
  core.driver_override(9, true);  // ADCS2_EN_DRIVER 9: forced in next to driver 3
  EXPECT_EQ(core.decide().coil_driver_mask, 0x10E);
  core.driver_override(0, true);   // out of 1..9: ignored
  core.driver_override(10, true);
  EXPECT_EQ(core.decide().coil_driver_mask, 0x10E);
  ASSERT_TRUE(core.request_diagnostics(1000000).accepted);
  core.step(1000000, false, {});
  EXPECT_EQ(core.mode(), adcs::modes::Mode::Diagnostics);
  EXPECT_EQ(core.decide().coil_driver_mask, 0x10E) << "overrides re-applied after the supervisor reset";
  core.driver_override(1, true);
  core.driver_override(9, false);
  EXPECT_EQ(core.decide().coil_driver_mask, 0x007);
}

/// Adcs1App on fakes: a fixed field spinning about z at 5 deg/s (B-dot commands x and y).
struct Rig {
  fakes::Clock clock;
  fakes::Pwm pwm[3];
  fakes::Gpio en[9];
  fakes::Gpio arb;
  fakes::Hmc6343Bus bus[2] = {fakes::Hmc6343Bus(&clock, [](TimeUs t, std::int16_t c[3]) { field(t, c); }),
                              fakes::Hmc6343Bus(&clock, [](TimeUs t, std::int16_t c[3]) { field(t, c); })};
  static void field(TimeUs t, std::int16_t c[3]) {
    const double a = 5.0 * 3.14159265358979 / 180.0 * static_cast<double>(t) * 1e-6;
    c[0] = static_cast<std::int16_t>(std::lround(200.0 * std::cos(a) + 50.0 * std::sin(a)));  // 0.1 uT/count
    c[1] = static_cast<std::int16_t>(std::lround(-200.0 * std::sin(a) + 50.0 * std::cos(a)));
    c[2] = 300;
  }
  adcs::fw::BoardHardware hw() { return fakes::board_hardware(clock, arb, bus, pwm, en); }
  std::uint16_t mask() const {
    std::uint16_t m = 0;
    for (int i = 0; i < 9; ++i) m = static_cast<std::uint16_t>(m | (en[i].level ? 1U << i : 0U));
    return m;
  }
  void run(adcs::fw::Adcs1App& app, TimeUs until_us) {
    for (; clock.t_us < until_us; clock.t_us += 1000) app.poll();
  }
};

// Eq. 7.12 per coil, Eq. 4.7 at the default 30 °C (control/bdot/scaling.hpp seed values):
// air core R = 63.07 Ω (1 + 3.93e-3 · 10.15 K), n A = 250 · 0.075²; iron core
// R = 7.95 Ω (1 + ...) + 62.5 Ω, μ n A = 1000 · 200 · π · 0.005².
double expected_duty(double m_Am2, bool iron) {
  const double f = 1.0 + 3.93e-3 * (30.0 - 19.85);
  const double r = iron ? 200.0 * 3.14159265358979 * 0.010 * 1.68e-8 / (3.14159265358979 * 0.065e-3 * 0.065e-3) * f + 62.5
                        : (1.25 / 0.01578) / (1.0 + 3.93e-3 * 65.15) * f;
  const double na = iron ? 1000.0 * 200.0 * 3.14159265358979 * 25e-6 : 250.0 * 0.075 * 0.075;
  double v = m_Am2 * r / na;
  v = v > 1.25 ? 1.25 : (v < -1.25 ? -1.25 : v);
  return 5000.0 + 1000.0 * v;
}

TEST(CoilMask, Adcs1DrivesOnlyTheMaskAndTheIronCoilCarriesItsAxis) {
  Rig rig;
  adcs::fw::Adcs1App app(rig.hw());
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  rig.run(app, 10050000);  // inside the on-time of a period
  EXPECT_EQ(rig.mask(), 0x007);
  app.modes().driver_override(1, false);  // X: second half
  rig.run(app, 11050000);
  EXPECT_EQ(rig.mask(), 0x00E);
  app.modes().driver_override(4, false);  // X: iron core, whose timing then applies to all
  rig.run(app, 12020000);                 // (27 % on-time: the iron core's slow discharge)
  EXPECT_EQ(rig.mask(), 0x046);
  rig.run(app, 12030000);
  EXPECT_EQ(rig.mask(), 0) << "off after 27 ms";
  rig.run(app, 12020000 + 100000);
  EXPECT_EQ(rig.mask(), 0x046);
  const auto& tm = app.telemetry();
  ASSERT_TRUE(tm.m_valid);
  ASSERT_GT(std::abs(tm.m_B_uAm2[0]), 100) << "B-dot commands an x dipole";
  // Duty resolution 1/10000 and the Q16 fixed point of ADCS1: 1 count.
  EXPECT_NEAR(rig.pwm[0].duty(), expected_duty(tm.m_B_uAm2[0] * 1e-6, true), 1.0);
  EXPECT_NEAR(rig.pwm[1].duty(), expected_duty(tm.m_B_uAm2[1] * 1e-6, false), 1.0);
  EXPECT_EQ(app.detumble().driver_mask(), 0x046);
}

/// Adcs1App in the flight start on fakes whose magnetometers also see the driven coils
/// (drivers/hbridge/coil_signature.hpp table, linear in the duty); `open` drops a coil's field.
struct ProbeRig {
  fakes::Clock clock;
  fakes::Pwm pwm[3];
  fakes::Gpio en[9];
  fakes::Gpio arb;
  bool open[9] = {};
  fakes::Hmc6343Bus bus[2] = {fakes::Hmc6343Bus(&clock, [this](TimeUs t, std::int16_t c[3]) { field(0, t, c); }),
                              fakes::Hmc6343Bus(&clock, [this](TimeUs t, std::int16_t c[3]) { field(1, t, c); })};
  void field(int unit, TimeUs t, std::int16_t c[3]) {
    Rig::field(t, c);
    for (int d = 0; d < 9; ++d) {
      if (!en[d].level || open[d]) continue;
      const double v = (pwm[d % 3].duty() - 5000) / 1250.0;
      for (int i = 0; i < 3; ++i) {
        c[i] = static_cast<std::int16_t>(c[i] + std::lround(adcs::drivers::kCoilSignature_nT[0][unit][d][i] * v / 100.0));
      }
    }
  }
  adcs::fw::BoardHardware hw() { return fakes::board_hardware(clock, arb, bus, pwm, en); }
  void run(adcs::fw::Adcs1App& app, TimeUs until_us) {
    for (; clock.t_us < until_us; clock.t_us += 1000) app.poll();
  }
};

/// An EEPROM whose boot record cannot be read (garbage everywhere): the flight start then
/// prefers detumbling (docs/MODES.md) and goes DIAGNOSTICS -> DETUMBLE without the wait.
class GarbageNvm final : public adcs::hal::Nvm {
 public:
  GarbageNvm() {
    for (std::size_t i = 0; i < sizeof mem_; ++i) mem_[i] = static_cast<std::uint8_t>(0x5A ^ (i * 37U));
  }
  std::size_t page_size() const override { return 64; }
  std::size_t page_count() const override { return 18; }
  adcs::Status read(std::size_t off, std::uint8_t* d, std::size_t n) override {
    if (off + n > sizeof mem_) return adcs::Status::OutOfRange;
    for (std::size_t i = 0; i < n; ++i) d[i] = mem_[off + i];
    return adcs::Status::Ok;
  }
  adcs::Status write_page(std::size_t off, const std::uint8_t* d, std::size_t n) override {
    if (off + n > sizeof mem_) return adcs::Status::OutOfRange;
    for (std::size_t i = 0; i < n; ++i) mem_[off + i] = d[i];
    return adcs::Status::Ok;
  }

 private:
  std::uint8_t mem_[64 * 18];
};

TEST(CoilProbe, HealthyCoilsPassAndAnOpenCoilIsLatchedAndReplaced) {
  ProbeRig rig;
  GarbageNvm nvm;
  adcs::fw::ModeHardware mh;
  mh.nvm = &nvm;
  mh.start = adcs::fw::StartMode::Boot;
  adcs::fw::Adcs1App app(rig.hw(), mh);
  ASSERT_EQ(app.init(), adcs::Status::Ok);
  rig.run(app, 10000000);
  ASSERT_EQ(app.modes().mode(), adcs::modes::Mode::Detumble);
  rig.run(app, 70000000);  // 60 s of probes: about 20 per driver
  for (int d = 0; d < 9; ++d) EXPECT_EQ(app.modes().supervisor().coil_fault(d), CoilFault::None) << d;
  EXPECT_EQ(app.modes().decide().coil_driver_mask, 0x007);
  // A probe period drives one driver alone; find one.
  bool single = false;
  for (TimeUs t = 70000000; t < 72000000 && !single; t += 1000) {
    rig.run(app, t + 1000);
    int on = 0;
    for (const auto& e : rig.en) on += e.level ? 1 : 0;
    single = on == 1;
  }
  EXPECT_TRUE(single);
  rig.open[0] = true;  // driver 1 (x, air core A)
  const TimeUs t_open = rig.clock.t_us;
  TimeUs t_latch = 0;
  for (TimeUs t = t_open; t < t_open + 30000000 && t_latch == 0; t += 100000) {
    rig.run(app, t + 100000);
    if (app.modes().supervisor().coil_fault(0) != CoilFault::None) t_latch = rig.clock.t_us;
  }
  ASSERT_NE(t_latch, 0U);
  EXPECT_EQ(app.modes().supervisor().coil_fault(0), CoilFault::NoField);
  std::printf("open driver 1 latched after %.1f s\n", static_cast<double>(t_latch - t_open) * 1e-6);
  EXPECT_LE(t_latch - t_open, 10000000U) << "3 failed trials of driver 1, one probe of it every 3 s";
  EXPECT_EQ(app.modes().decide().coil_driver_mask, 0x00E);
  EXPECT_GE(app.modes().counters().faults_detected, 1U);
  rig.run(app, rig.clock.t_us + 30000000);
  for (int d = 1; d < 9; ++d) EXPECT_EQ(app.modes().supervisor().coil_fault(d), CoilFault::None) << d;
}

// DIAGNOSTICS actuator check (issue F deliverable 4): every driver driven alone, the field
// change at both magnetometers against the signature; one open coil fails (latched, replaced).
TEST(CoilProbe, DiagnosticsDrivesEveryCoilAndFailsTheOpenOne) {
  for (const bool open : {false, true}) {
    ProbeRig rig;
    rig.open[0] = open;  // driver 1
    GarbageNvm nvm;
    adcs::fw::ModeHardware mh;
    mh.nvm = &nvm;
    mh.start = adcs::fw::StartMode::Boot;
    adcs::fw::Adcs1App app(rig.hw(), mh);
    ASSERT_EQ(app.init(), adcs::Status::Ok);
    double t_diag = -1.0;
    std::uint16_t seen = 0;
    for (TimeUs t = 0; t < 10000000 && t_diag < 0.0; t += 1000) {
      rig.run(app, t + 1000);
      std::uint16_t m = 0;
      for (int d = 0; d < 9; ++d) m = static_cast<std::uint16_t>(m | (rig.en[d].level ? 1U << d : 0U));
      if (app.modes().mode() == adcs::modes::Mode::Diagnostics) seen = static_cast<std::uint16_t>(seen | m);
      if (app.modes().mode() == adcs::modes::Mode::Detumble) t_diag = static_cast<double>(rig.clock.t_us) * 1e-6;
    }
    ASSERT_GT(t_diag, 0.0) << "DIAGNOSTICS -> DETUMBLE (unreadable boot record)";
    std::printf("open=%d: DIAGNOSTICS ended at %.1f s, pass 0x%03X fail 0x%03X\n", open, t_diag,
                app.modes().diag_coil_pass(), app.modes().diag_coil_fail());
    EXPECT_LE(t_diag, 6.5) << "check deadline kDiagMaxSamples = 6 s";
    EXPECT_EQ(seen, 0x1FF) << "every driver was driven";
    EXPECT_EQ(app.modes().diag_coil_pass(), open ? 0x1FE : 0x1FF);
    EXPECT_EQ(app.modes().diag_coil_fail(), open ? 0x001 : 0x000);
    EXPECT_EQ(app.modes().supervisor().coil_fault(0), open ? CoilFault::NoField : CoilFault::None);
    EXPECT_EQ(app.modes().decide().coil_driver_mask, open ? 0x00E : 0x007);
  }
}

}  // namespace
