// PointingTask (firmware/adcs2/pointing_task.hpp) gating without the simulator: the reasons it
// refuses to command a dipole, and the reference selection by point_ref. The closed loop with
// the estimator is tests/sim/pointing_test.cpp.
#include <gtest/gtest.h>

#include "firmware/adcs2/pointing_task.hpp"

namespace {

using adcs::fw::PointState;

// AAUSAT-II (NORAD 32788), seed 001 §2.1.2; the epoch of host_sim/scenarios/pointing_nadir.toml.
constexpr const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
constexpr const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";

adcs::fw::EstimationConfig est_config() {
  adcs::fw::EstimationConfig c;
  c.tle_line1 = kL1;
  c.tle_line2 = kL2;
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
