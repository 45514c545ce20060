// PointingTask (firmware/adcs2/pointing_task.hpp) gating without the simulator: the reasons it
// refuses to command a dipole, and the reference selection by point_ref. The closed loop with
// the estimator is tests/sim/pointing_test.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "estimation/frames/orbit_frame.hpp"
#include "firmware/adcs2/pointing_task.hpp"
#include "tests/support/static_board_adc.hpp"
#include "tests/support/tle_fixture.hpp"

namespace {

using adcs::fw::PointState;

adcs::fw::EstimationConfig est_config() {
  adcs::fw::EstimationConfig c;
  c.tle_line1 = adcs::test::kTleA1;  // AAUSAT-II, the scenarios' orbit
  c.tle_line2 = adcs::test::kTleA2;
  c.utc_at_t0 = adcs::est::JulianDate{2455110.5, 0.84114583};  // 2009-10-06 20:11:15 UTC
  return c;
}

adcs::fw::DetumbleTelemetry field_sample() {
  adcs::fw::DetumbleTelemetry m;
  m.b_B_nT[0] = 20000;
  m.b_B_nT[1] = -10000;
  m.b_B_nT[2] = 30000;
  m.b_valid = true;
  m.b_t_us = 1000000;
  return m;
}

TEST(PointingTask, InactiveOutsidePointing) {
  adcs::fw::PointingTask p;
  adcs::fw::EstimationTask est;
  p.step(1000000, false, adcs::modes::ConfigParams{}, est, field_sample());
  EXPECT_EQ(p.telemetry().state, PointState::Inactive);
  EXPECT_FALSE(p.dipole().valid);
  EXPECT_FALSE(p.nadir_law());  // the estimator keeps its default rate process noise
  EXPECT_EQ(p.telemetry().steps, 1U);
}

TEST(PointingTask, NoOrbitWithoutTleThenNoEstimateWithoutSensors) {
  adcs::fw::PointingTask p;
  adcs::fw::EstimationTask est;
  p.step(1000000, true, adcs::modes::ConfigParams{}, est, field_sample());
  EXPECT_EQ(p.telemetry().state, PointState::NoOrbit);  // not configured: no onboard orbit
  ASSERT_EQ(est.configure(est_config(), nullptr), adcs::Status::Ok);
  est.step(1000000, field_sample());  // models run; no gyro / sun: the UKF cannot initialise
  ASSERT_TRUE(est.models_valid());
  // SGP4 orbit of AAUSAT-II: |r| within its 600-660 km altitude band, |v| ≈ 7.5 km/s.
  EXPECT_NEAR(est.model_r_N_km().norm(), 6378.0 + 630.0, 40.0);
  EXPECT_NEAR(est.model_v_N_km_s().norm(), 7.54, 0.05);
  p.step(1000000, true, adcs::modes::ConfigParams{}, est, field_sample());
  EXPECT_EQ(p.telemetry().state, PointState::NoEstimate);
  EXPECT_FALSE(p.dipole().valid);
  EXPECT_FALSE(p.nadir_law());  // ref 3 selected, but no law ran
  EXPECT_EQ(p.telemetry().active_steps, 0U);
}

// A trusted estimate after 30 s from the static board stand-in and the field sample mag (trust
// gate opened to 1 rad; est_config's epoch: the scenario's sunlit start). Returns the time.
adcs::TimeUs run_trusted(adcs::fw::EstimationTask& est, adcs::test::StaticBoardAdc& adc,
                         adcs::fw::DetumbleTelemetry mag = field_sample()) {
  adcs::fw::EstimationConfig c = est_config();
  c.trust_sigma_rad = 1.0F;
  EXPECT_EQ(est.configure(c, &adc), adcs::Status::Ok);
  adcs::TimeUs now = 0;
  adcs::test::run_estimation_seconds(est, 30, now, mag);
  EXPECT_TRUE(est.output().valid);
  return now;
}

// Ref 3 runs the nadir law, so nadir_law() is true and the estimator is told to use its nadir
// rate process noise; the inertial hold (ref 5, the PD) and the slew (7, the pass law) are not
// nadir; a ground-station ref is nadir exactly between passes. At 20:11:45 UTC AAUSAT-II is over
// Aalborg (in the pass) and in Nuuk's pre-pass.
TEST(PointingTask, NadirLawFollowsTheReference) {
  using adcs::fw::PassPhase;
  adcs::fw::EstimationTask est;
  adcs::test::StaticBoardAdc adc;
  adcs::TimeUs now = run_trusted(est, adc);
  adcs::fw::PointingTask p;
  adcs::modes::ConfigParams params;
  adcs::fw::DetumbleTelemetry mag = field_sample();
  mag.b_t_us = now;
  const auto step = [&](std::uint8_t ref) {
    params.point_ref = ref;
    p.step(now, true, params, est, mag);
    return p.nadir_law();
  };
  EXPECT_TRUE(step(3));
  EXPECT_EQ(p.telemetry().state, PointState::Active);
  EXPECT_FALSE(step(5));
  EXPECT_EQ(p.telemetry().law, adcs::fw::PointLaw::Pd);
  EXPECT_FALSE(step(7));
  EXPECT_FALSE(step(1));
  EXPECT_EQ(p.telemetry().pass, PassPhase::PrePass);
  EXPECT_FALSE(step(2));
  EXPECT_EQ(p.telemetry().pass, PassPhase::Pass);
  params.point_ref = 3;
  p.step(now, false, params, est, mag);  // left POINTING
  EXPECT_FALSE(p.nadir_law());

  // Aalborg's antipode (57.05°S 170.08°W, a user site in ref slot 2) is far below the horizon.
  params.ref_lat_e7[1] = -570488000;
  params.ref_lon_e7[1] = -1700783000;
  EXPECT_TRUE(step(2));
  EXPECT_EQ(p.telemetry().pass, PassPhase::Between);
}

// nadir_held(): kHoldSteps nadir steps below kHoldEnterRad; a step of another law starts the
// count again. The stand-in's field and Sun are the onboard models' in the orbit frame, so the
// body rests at nadir (the 30 s of the filter's start turn O by 1.9° against it).
TEST(PointingTask, NadirHoldSettlesAfterItsSteps) {
  adcs::fw::EstimationTask probe;
  adcs::test::StaticBoardAdc adc;
  ASSERT_EQ(probe.configure(est_config(), &adc), adcs::Status::Ok);
  probe.step(1000000, field_sample());
  ASSERT_TRUE(probe.models_valid());
  const auto dcm = adcs::est::dcm_ON(probe.model_r_N_km(), probe.model_v_N_km_s());
  ASSERT_TRUE(dcm.ok());
  const adcs::math::Vec3f b_O = dcm.value() * probe.model_field_N_nT();
  const adcs::math::Vec3f s_O = dcm.value() * probe.model_sun_N();
  adcs::fw::DetumbleTelemetry mag = field_sample();
  for (int a = 0; a < 3; ++a) {
    mag.b_B_nT[a] = static_cast<std::int32_t>(std::lround(b_O[a]));
    adc.sun_B[a] = double(s_O[a]);
  }
  adcs::fw::EstimationTask est;
  const adcs::TimeUs now = run_trusted(est, adc, mag);
  adcs::fw::PointingTask p;
  adcs::modes::ConfigParams params;
  mag.b_t_us = now;
  const auto step = [&](std::uint8_t ref) {
    params.point_ref = ref;
    p.step(now, true, params, est, mag);
    return p.nadir_held();
  };
  for (int k = 1; k < adcs::fw::PointingTask::kHoldSteps; ++k) ASSERT_FALSE(step(3)) << "step " << k;
  ASSERT_LT(p.telemetry().error_rad, adcs::fw::PointingTask::kHoldEnterRad);
  EXPECT_TRUE(step(3));
  EXPECT_TRUE(step(3));
  EXPECT_FALSE(step(5));  // the inertial hold: not nadir
  EXPECT_FALSE(step(3));  // counting again from 1
  std::printf("nadir error at rest %.2f deg\n", double(p.telemetry().error_rad) * 57.29578);
}

TEST(PointingTask, ConfigureRejectsInvalidGains) {
  adcs::fw::PointingTask p;
  adcs::control::pointing::PointingConfig c = adcs::control::pointing::PointingConfig::designed();
  c.duty = 0.0F;
  EXPECT_EQ(p.configure(c), adcs::Status::InvalidArgument);
  EXPECT_FLOAT_EQ(p.config().duty, 0.88F);  // kept the designed preset
  c.duty = 0.5F;
  EXPECT_EQ(p.configure(c), adcs::Status::Ok);
  EXPECT_FLOAT_EQ(p.config().duty, 0.5F);
}

}  // namespace
