// ADCS2 estimation task (firmware/adcs2/estimation_task) bad input and bookkeeping, with a
// static board-ADC stand-in (gyros at the null voltage, photodiodes lit for a fixed Sun):
// malformed TLE refused; no ADC → no init (WaitingInit), never a valid output; a clock 40
// years past the TLE epoch → NoOrbit with the reason (IGRF date) in telemetry; NaN-free output and
// 10 Hz gyro bookkeeping when running; eclipse from the onboard model gates the Sun; the
// nadir-pointing rate process noises (set_rate_noise) make the rate follow the gyro faster; the
// residual-dipole RLS samples also while the coils drive large dipoles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "estimation/time/calendar.hpp"
#include "firmware/adcs2/estimation_task.hpp"
#include "tests/support/static_board_adc.hpp"
#include "tests/support/tle_fixture.hpp"

namespace {

using namespace adcs;

constexpr const char* kL1 = test::kTleA1;  // the scenarios' AAUSAT-II elements
constexpr const char* kL2 = test::kTleA2;

using StaticAdc = test::StaticBoardAdc;  // gyros still, photodiodes lit, 28 °C

fw::EstimationConfig config(int year, int month, int day, int hour, int minute) {
  fw::EstimationConfig c;
  c.tle_line1 = kL1;
  c.tle_line2 = kL2;
  est::CalendarDate d;
  d.year = year; d.month = month; d.day = day; d.hour = hour; d.minute = minute;
  c.utc_at_t0 = est::jd_from_calendar(d).value();
  return c;
}

fw::DetumbleTelemetry mag_at(TimeUs t) {
  fw::DetumbleTelemetry m;
  m.b_B_nT[0] = 12000; m.b_B_nT[1] = -20000; m.b_B_nT[2] = 30000;
  m.b_valid = true;
  m.b_t_us = t;
  return m;
}

void run_seconds(fw::EstimationTask& t, int n, TimeUs& now) { test::run_estimation_seconds(t, n, now, mag_at(now)); }

TEST(EstimationTask, MalformedTleIsRefused) {
  fw::EstimationTask t;
  fw::EstimationConfig c = config(2009, 10, 6, 20, 11);
  char bad[70];
  for (int i = 0; i < 69; ++i) bad[i] = kL2[i];
  bad[69] = 0;
  bad[68] = bad[68] == '7' ? '8' : '7';  // checksum
  c.tle_line2 = bad;
  EXPECT_EQ(t.configure(c, nullptr), Status::InvalidArgument);
  EXPECT_FALSE(t.configured());
  c.tle_line2 = nullptr;
  EXPECT_EQ(t.configure(c, nullptr), Status::InvalidArgument);
  TimeUs now = 0;
  run_seconds(t, 3, now);
  EXPECT_FALSE(t.output().valid);
  EXPECT_EQ(t.telemetry().state, fw::EstState::NotConfigured);
}

TEST(EstimationTask, NoSensorsNeverInitialises) {
  fw::EstimationTask t;
  ASSERT_EQ(t.configure(config(2009, 10, 6, 20, 11), nullptr), Status::Ok);
  TimeUs now = 0;
  run_seconds(t, 20, now);
  EXPECT_FALSE(t.output().valid);
  EXPECT_EQ(t.telemetry().state, fw::EstState::WaitingInit);
  EXPECT_EQ(t.telemetry().inits, 0u);
  EXPECT_EQ(t.telemetry().gyro_invalid, 200u);
  // The onboard models still run: the field is an IGRF magnitude at ~640 km.
  const double b = t.model_field_N_nT().cast<double>().norm();
  EXPECT_GT(b, 15000.0);
  EXPECT_LT(b, 60000.0);
}

TEST(EstimationTask, StaleTleGivesNoOrbit) {
  fw::EstimationTask t;
  StaticAdc adc;
  ASSERT_EQ(t.configure(config(2049, 10, 6, 20, 11), &adc), Status::Ok);  // 40 years after epoch
  TimeUs now = 0;
  run_seconds(t, 2, now);
  EXPECT_EQ(t.telemetry().state, fw::EstState::NoOrbit);
  // 2049 is past IGRF-14's validity (2030): the field model refuses the date (bit 1).
  EXPECT_EQ(t.telemetry().model_faults, 2u);
  EXPECT_FALSE(t.output().valid);
}

TEST(EstimationTask, RunsFiniteWithSensorsAndCountsGyroSamples) {
  fw::EstimationTask t;
  StaticAdc adc;
  fw::EstimationConfig c = config(2009, 10, 6, 20, 11);  // sunlit (the sim scenario)
  c.trust_sigma_rad = 1.0f;  // bookkeeping here; the trust gate has its own test
  ASSERT_EQ(t.configure(c, &adc), Status::Ok);
  TimeUs now = 0;
  run_seconds(t, 30, now);
  ASSERT_FALSE(t.telemetry().eclipse);
  EXPECT_EQ(t.telemetry().inits, 1u);
  EXPECT_TRUE(t.output().valid);
  EXPECT_EQ(t.output().t_us, now);
  EXPECT_EQ(t.telemetry().gyro_samples, 300u);
  EXPECT_TRUE(std::isfinite(t.output().value.q_BN.norm()));
  EXPECT_NEAR(t.output().value.q_BN.norm(), 1.0f, 1e-5f);
  EXPECT_TRUE(t.output().value.omega_BN_B.allFinite());
  EXPECT_EQ(t.telemetry().p_resets, 0u);
  EXPECT_TRUE(t.sun_measurement().valid);
  // Sun vector from the stand-in currents: direction (0.6, 0.5, 0.62) normalised.
  const math::Vec3f s = math::Vec3f(0.6f, 0.5f, 0.62f).normalized();
  EXPECT_GT(t.sun_measurement().value.s_B.dot(s), std::cos(0.05f));
}

// set_rate_noise: Q_ω = q_omega_nadir (1e-7 rad²/s²) in the nadir capture, so the rate estimate
// follows a step of the gyro within a few seconds (Kalman time constant √(R_gyro / Q_ω) ≈ 3.5 s
// against ≈ 35 s with the default 1e-9); q_omega_hold (2e-8, ≈ 7.8 s) in between. The bias state
// takes part of the step in all three, so after 10 s the rate has followed 76 % of the step in
// the capture, 53 % in the hold and 12 % with the default.
TEST(EstimationTask, PointingRateNoiseFollowsTheGyroFaster) {
  constexpr float kStep = 0.01f;  // [rad/s] 0.57°/s about x
  const fw::RateNoise noise[3] = {fw::RateNoise::Default, fw::RateNoise::NadirHold, fw::RateNoise::NadirCapture};
  float followed[3] = {0.0f, 0.0f, 0.0f};
  for (int k = 0; k < 3; ++k) {
    fw::EstimationTask t;
    StaticAdc adc;
    fw::EstimationConfig c = config(2009, 10, 6, 20, 11);
    c.trust_sigma_rad = 1.0f;
    ASSERT_EQ(t.configure(c, &adc), Status::Ok);
    t.set_rate_noise(noise[k]);
    TimeUs now = 0;
    run_seconds(t, 60, now);
    const float w0 = t.output().value.omega_BN_B.x();
    adc.gyro_x_V = double(kStep * c.gyro.sensitivity_V_per_rad_s[0]);
    run_seconds(t, 10, now);
    followed[k] = (t.output().value.omega_BN_B.x() - w0) / kStep;
    std::printf("rate noise %d: %.3f of the step followed\n", k, double(followed[k]));
  }
  EXPECT_LT(followed[0], 0.3f);  // measured 0.116
  EXPECT_GT(followed[1], followed[0] + 0.1f);  // measured 0.531
  EXPECT_LT(followed[1], followed[2] - 0.1f);
  EXPECT_GT(followed[2], 0.6f);  // measured 0.763
  EXPECT_LE(followed[2], 1.05f);
  fw::EstimationTask bad;
  for (const float v : {-1e-7f, float(NAN)}) {
    fw::EstimationConfig c = config(2009, 10, 6, 20, 11);
    c.q_omega_nadir = v;
    EXPECT_EQ(bad.configure(c, nullptr), Status::InvalidArgument);
    c = config(2009, 10, 6, 20, 11);
    c.q_omega_hold = v;
    EXPECT_EQ(bad.configure(c, nullptr), Status::InvalidArgument);
  }
}

// The estimate is flagged valid from the first step whose 1σ is at or below trust_sigma_rad
// after the initialisation (EstState::Converging before), and stays valid (latched) after.
TEST(EstimationTask, EstimateIsValidOnlyOnceTheFilterTrustsItself) {
  fw::EstimationTask t;
  StaticAdc adc;
  const fw::EstimationConfig c = config(2009, 10, 6, 20, 11);
  ASSERT_EQ(t.configure(c, &adc), Status::Ok);
  TimeUs now = 0;
  int first_valid = -1, converging_steps = 0;
  float sigma_max_before = 0.0f, sigma_at_first = 0.0f;
  for (int s = 0; s < 600; ++s) {
    run_seconds(t, 1, now);
    const auto& o = t.output();
    if (t.telemetry().inits == 0) continue;
    if (first_valid < 0 && !o.valid) {
      EXPECT_EQ(t.telemetry().state, fw::EstState::Converging);
      ++converging_steps;
      sigma_max_before = std::fmax(sigma_max_before, o.value.sigma_att_rad);
    } else if (first_valid < 0) {
      first_valid = s;
      sigma_at_first = o.value.sigma_att_rad;
    } else {
      EXPECT_TRUE(o.valid) << "at " << s << " s: valid is latched after the first trust";
    }
  }
  ASSERT_GE(first_valid, 0) << "1σ never came below " << c.trust_sigma_rad << " rad";
  EXPECT_GT(converging_steps, 0);  // the Wahba start's P0 (11° full angle) is above the 1.2° gate
  EXPECT_GT(sigma_max_before, c.trust_sigma_rad);
  EXPECT_LE(sigma_at_first, c.trust_sigma_rad);
  EXPECT_EQ(t.telemetry().state, fw::EstState::Running);
}

TEST(EstimationTask, EclipseFromTheOnboardModelGatesTheSun) {
  fw::EstimationTask t;
  StaticAdc adc;
  ASSERT_EQ(t.configure(config(2009, 10, 6, 19, 54), &adc), Status::Ok);  // TLE epoch: in eclipse
  TimeUs now = 0;
  run_seconds(t, 5, now);
  EXPECT_TRUE(t.telemetry().eclipse);
  EXPECT_EQ(t.telemetry().state, fw::EstState::WaitingInit);  // Wahba needs the Sun
  EXPECT_FALSE(t.output().valid);
}

// The residual-dipole RLS samples every clean step of a trusted filter, also while the coils
// drive B-dot-size dipoles (0.015 A m² per axis here). Session 13 (docs/POINTING.md) removed the
// gate that skipped steps above 8 mA m²: it selected samples by the controller's answer to the
// residual and left the estimate 2× less consistent over the nadir Monte Carlo.
TEST(EstimationTask, ResidualDipoleIsSampledWhateverTheCoilsDrive) {
  fw::EstimationTask t;
  StaticAdc adc;
  fw::EstimationConfig c = config(2009, 10, 6, 20, 11);
  c.trust_sigma_rad = 1.0f;
  ASSERT_EQ(t.configure(c, &adc), Status::Ok);
  fw::DetumbleTelemetry coils = mag_at(0);
  for (std::int32_t& m : coils.m_avg_B_uAm2) m = 15000;  // [µA m²] realised by the coils
  TimeUs now = 0;
  test::run_estimation_seconds(t, 20, now, coils, true);
  int sampled = 0;
  for (int s = 0; s < 20; ++s) {
    test::run_estimation_seconds(t, 1, now, coils, true);
    sampled += (t.telemetry().residual_flags & 4u) != 0 ? 1 : 0;
  }
  ASSERT_TRUE(t.output().valid);
  EXPECT_EQ(sampled, 20);  // every step of the last 20 (the 8 mA m² gate took none)
  EXPECT_GE(t.telemetry().residual_samples, 20u);
}

}  // namespace
