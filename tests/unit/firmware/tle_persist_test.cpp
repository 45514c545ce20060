// ADCS_TLE on the board application (issue F deliverables 2-3, App. H.1.1 "TLE updates for the
// ADCS2"): fw::AppTcTarget -> Adcs2App (fw::OrbitInputs) -> EstimationTask::set_tle, then the
// parameter record kRecTle (three copies). References: TLE A/B (tests/support/tle_fixture.hpp)
// propagated by an independent est::Sgp4 at the same instant; the onboard orbit is float
// (EstimationTask::model_r_N_km), so it must agree within 1 m of 7000 km (float: 0.5 m).
// Also: a reboot keeps the orbit (stored, reloaded, estimator configured with the same
// epoch), a bad TLE is refused with the field and reason and leaves the old one, ADCS1 has no
// TLE record, commanded reboots through ModeCore are not short boots (docs/MODES.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "estimation/sgp4/sgp4.hpp"
#include "estimation/time/calendar.hpp"
#include "firmware/adcs2/adcs2_app.hpp"
#include "firmware/common/app_tc_target.hpp"
#include "tests/support/tle_fixture.hpp"

namespace {

using adcs::Status;
using adcs::TimeUs;
using namespace adcs::test;

class StepClock final : public adcs::hal::Clock {
 public:
  TimeUs now_us() override { return t; }
  TimeUs t = 0;
};

/// UTC at board time 0: 2009-10-06 21:00 UTC (about 1.1 h after TLE A's epoch).
adcs::est::JulianDate utc0() {
  adcs::est::CalendarDate d;
  d.year = 2009; d.month = 10; d.day = 6; d.hour = 21;
  return adcs::est::jd_from_calendar(d).value();
}

/// Position [km] of a TLE at board time t_us (UTC = utc0 + t), the reference.
adcs::math::Vec3d reference_r_km(const char* l1, const char* l2, TimeUs t_us) {
  adcs::est::Tle tle;
  EXPECT_TRUE(adcs::est::parse_tle(l1, l2, tle).ok());
  adcs::est::Sgp4 s;
  EXPECT_EQ(s.init(tle), adcs::est::Sgp4Error::None);
  const adcs::est::JulianDate u = utc0();
  adcs::math::Vec3d r, v;
  EXPECT_EQ(s.propagate_jd(u.day, u.frac + static_cast<double>(t_us) * 1e-6 / 86400.0, r, v),
            adcs::est::Sgp4Error::None);
  return r;
}

/// One ADCS2 boot on a persistent NVM: application, telecommand target, estimator set-up
/// without a default orbit (the flight case: the orbit only comes from ADCS_TLE).
struct Board {
  adcs::fw::RamNvm& nvm;
  StepClock clock;
  std::unique_ptr<adcs::fw::Adcs2App> app;
  std::unique_ptr<adcs::fw::AppTcTarget> tc;

  explicit Board(adcs::fw::RamNvm& n, adcs::modes::ResetCause cause = adcs::modes::ResetCause::PowerOn) : nvm(n) {
    adcs::fw::ModeHardware mh;
    mh.nvm = &nvm;
    mh.reset_cause = cause;
    app = std::make_unique<adcs::fw::Adcs2App>(clock, mh);
    EXPECT_EQ(app->init(), Status::Ok);
    tc = std::make_unique<adcs::fw::AppTcTarget>(app->modes());
    tc->set_orbit_inputs(&app->orbit_inputs());
    tc->load();
    adcs::fw::EstimationConfig base;
    base.utc_at_t0 = utc0();
    EXPECT_EQ(app->set_estimation_config(base, nullptr, true), Status::Ok);
  }
  adcs::modes::TleUpload upload(const char* l1, const char* l2) {
    const auto b = tle_bytes(l1, l2);
    return tc->upload_tle(b.data());
  }
  /// The estimator's orbit at t_us (one 1 Hz step; no sensors: the models still run).
  adcs::math::Vec3d onboard_r_km(TimeUs t_us) {
    app->estimation().step(t_us, adcs::fw::DetumbleTelemetry{});
    EXPECT_TRUE(app->estimation().models_valid());
    return app->estimation().model_r_N_km().cast<double>();
  }
  std::string stored_line1() {
    adcs::modes::TleRecord r;
    EXPECT_EQ(app->modes().store().read(adcs::modes::kRecTle, r.lines, sizeof r.lines), Status::Ok);
    return std::string(reinterpret_cast<const char*>(r.lines), 69);
  }
};

TEST(TlePersist, UploadIsStoredAndSurvivesAReboot) {
  adcs::fw::RamNvm nvm;  // the board's EEPROM: outlives the boots below
  {
    Board b(nvm);
    EXPECT_FALSE(b.app->estimation().configured()) << "no orbit before ADCS_TLE";
    EXPECT_FALSE(b.tc->ram().tle_valid);
    const adcs::modes::TleUpload u = b.upload(kTleA1, kTleA2);
    ASSERT_EQ(u.status, Status::Ok) << u.reason;
    EXPECT_EQ(u.epoch_year, 9);
    EXPECT_EQ(u.epoch_day_x1e3, 279829U);  // 279.82913737 d
    ASSERT_TRUE(b.app->estimation().configured());
    EXPECT_EQ(b.stored_line1(), kTleA1);
    EXPECT_LT((b.onboard_r_km(10000000) - reference_r_km(kTleA1, kTleA2, 10000000)).norm(), 1e-3);
  }
  Board b(nvm, adcs::modes::ResetCause::Watchdog);  // RAM gone, EEPROM kept
  EXPECT_TRUE(b.app->tle_from_store());
  EXPECT_STREQ(b.app->tle_line(1), kTleA1);
  EXPECT_STREQ(b.app->tle_line(2), kTleA2);
  EXPECT_TRUE(b.tc->ram().tle_valid);
  EXPECT_EQ(b.tc->ram().tle_epoch_year, 9);
  EXPECT_EQ(b.tc->ram().tle_epoch_day_x1e3, 279829U) << "same epoch after the reboot";
  ASSERT_TRUE(b.app->estimation().configured()) << "configured at boot from the stored TLE";
  const TimeUs t = 600000000;  // 10 min into the boot
  const double err_km = (b.onboard_r_km(t) - reference_r_km(kTleA1, kTleA2, t)).norm();
  EXPECT_LT(err_km, 1e-3);
  std::printf("after reboot: onboard orbit vs SGP4(TLE A) %.3f m\n", err_km * 1e3);
}

TEST(TlePersist, UpdateReplacesTheOrbitAndKeepsTheFilterRunning) {
  adcs::fw::RamNvm nvm;
  Board b(nvm);
  ASSERT_EQ(b.upload(kTleA1, kTleA2).status, Status::Ok);
  const TimeUs t = 100000000;
  (void)b.onboard_r_km(t);
  const std::uint32_t steps = b.app->estimation().telemetry().steps;
  const adcs::modes::TleUpload u = b.upload(kTleB1, kTleB2);
  ASSERT_EQ(u.status, Status::Ok) << u.reason;
  EXPECT_EQ(u.epoch_day_x1e3, 280500U);
  EXPECT_EQ(b.app->estimation().telemetry().steps, steps) << "not reconfigured: SGP4 only";
  const adcs::math::Vec3d r = b.onboard_r_km(t + 1000000);
  EXPECT_LT((r - reference_r_km(kTleB1, kTleB2, t + 1000000)).norm(), 1e-3);
  // A and B differ by hundreds of km here: the check above can tell them apart.
  EXPECT_GT((r - reference_r_km(kTleA1, kTleA2, t + 1000000)).norm(), 10.0);
  EXPECT_EQ(b.stored_line1(), kTleB1);
}

TEST(TlePersist, BadTleIsRefusedWithAReasonAndLeavesTheOldOne) {
  adcs::fw::RamNvm nvm;
  Board b(nvm);
  ASSERT_EQ(b.upload(kTleA1, kTleA2).status, Status::Ok);
  const std::uint32_t seq = b.app->modes().store().sequence(adcs::modes::kRecTle);
  // Inclination 197.9326 deg (> 180): refused by the strict parse's range check (the
  // column-69 checksum recomputed, so the decoder's format check passes).
  std::string bad2 = kTleB2;
  bad2[8] = '1';
  bad2[9] = '9';
  int sum = 0;
  for (int i = 0; i < 68; ++i) sum += bad2[i] >= '0' && bad2[i] <= '9' ? bad2[i] - '0' : bad2[i] == '-' ? 1 : 0;
  bad2[68] = static_cast<char>('0' + sum % 10);
  const adcs::modes::TleUpload u = b.upload(kTleB1, bad2.c_str());
  EXPECT_NE(u.status, Status::Ok);
  EXPECT_STREQ(u.field, "line2.inclination");
  EXPECT_GT(std::strlen(u.reason), 0U);
  EXPECT_EQ(b.app->modes().store().sequence(adcs::modes::kRecTle), seq) << "store not written";
  EXPECT_EQ(b.stored_line1(), kTleA1);
  EXPECT_STREQ(b.app->tle_line(1), kTleA1);
  EXPECT_EQ(b.tc->ram().tle_epoch_day_x1e3, 279829U);
  const TimeUs t = 5000000;
  EXPECT_LT((b.onboard_r_km(t) - reference_r_km(kTleA1, kTleA2, t)).norm(), 1e-3) << "estimator keeps A";
}

TEST(TlePersist, Adcs1HasNoTleRecordAndRefusesWithAReason) {
  adcs::fw::RamNvm nvm;
  adcs::fw::ModeHardware mh;
  mh.nvm = &nvm;
  adcs::fw::ModeCore core(adcs::modes::Board::Adcs1, mh);
  ASSERT_EQ(core.init(0), Status::Ok);
  EXPECT_EQ(core.store().record_count(), static_cast<std::size_t>(adcs::modes::kRecTle));
  adcs::fw::AppTcTarget tc(core);
  tc.load();
  const auto bytes = tle_bytes(kTleA1, kTleA2);
  const adcs::modes::TleUpload u = tc.upload_tle(bytes.data());
  EXPECT_EQ(u.status, Status::Unsupported);
  EXPECT_NE(std::string(u.reason).find("ADCS2"), std::string::npos) << u.reason;
}

// Reset-storm guard through ModeCore and its boot record: 6 reboots 30 s apart (storm limit 3
// short boots, 300 s minimum uptime): commanded -> never held, each boot reports Commanded;
// watchdog -> held in IDLE with the actuators off at the 4th.
TEST(TlePersist, CommandedRebootsThroughTheBootRecordAreNotAStorm) {
  for (const bool commanded : {true, false}) {
    adcs::fw::RamNvm nvm;
    adcs::fw::ModeHardware mh;
    mh.nvm = &nvm;
    mh.start = adcs::fw::StartMode::Detumble;  // DETUMBLE from the first period
    // What the reset controller reports after the reboot service's reset / a hang.
    const adcs::modes::ResetCause hw = commanded ? adcs::modes::ResetCause::Software : adcs::modes::ResetCause::Watchdog;
    const adcs::modes::ResetCause want = commanded ? adcs::modes::ResetCause::Commanded : hw;
    TimeUs t = 0;
    int held_at = 0;
    for (int k = 0; k <= 6 && held_at == 0; ++k) {
      adcs::fw::ModeCore core(adcs::modes::Board::Adcs2, mh);
      ASSERT_EQ(core.init(t), Status::Ok);
      if (k > 0) {
        EXPECT_EQ(core.persist().last_reset_cause, static_cast<std::uint8_t>(want));
      }
      const TimeUs up = k == 0 ? 400000000 : 30000000;  // a long first boot, then 30 s each
      for (const TimeUs end = t + up; t < end; t += 100000) core.step(t, false, {});
      if (core.machine().storm_hold()) held_at = k;
      if (commanded) {
        EXPECT_EQ(core.prepare_commanded_reset(t), Status::Ok);
      }
      mh.reset_cause = hw;
    }
    if (commanded) {
      EXPECT_EQ(held_at, 0);
    } else {
      EXPECT_EQ(held_at, 4);
    }
  }
}

}  // namespace
