// LqrSchedule (firmware/adcs2/lqr_schedule.hpp): the onboard field prediction feeding the
// time-varying LQR, the timing of its tables (start lead, refresh at half a table, no gap), and
// the gains equal to one lqr_sweep over the same prediction.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/frames/orbit_frame.hpp"
#include "firmware/adcs2/lqr_schedule.hpp"

namespace {

using adcs::Status;
using adcs::TimeUs;
namespace cp = adcs::control::pointing;

// AAUSAT-II (NORAD 32788), seed 001 §2.1.2; the epoch of host_sim/scenarios/pointing_nadir.toml.
constexpr const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
constexpr const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";
constexpr TimeUs kS = 1000000;
const adcs::math::Vec3f kInertia(0.0022F, 0.0022F, 0.0017F);  // Table B.2 (PointingConfig::designed)

/// An EstimationTask whose onboard models ran once at t = 1 s (no sensors: no attitude needed).
struct Models {
  adcs::fw::EstimationTask est;
  Models() {
    adcs::fw::EstimationConfig c;
    c.tle_line1 = kL1;
    c.tle_line2 = kL2;
    c.utc_at_t0 = adcs::est::JulianDate{2455110.5, 0.84114583};  // 2009-10-06 20:11:15 UTC
    EXPECT_EQ(est.configure(c, nullptr), Status::Ok);
    adcs::fw::DetumbleTelemetry m;
    est.step(kS, m);
    EXPECT_TRUE(est.models_valid());
  }
};

/// The onboard prediction at t0 + k · 10 s, as lqr_sweep's field function.
auto predicted_field(const Models& m, TimeUs t0) {
  return [&m, t0](int k) {
    adcs::math::Vec3f b;
    EXPECT_EQ(m.est.predict_field_O_T(t0 + TimeUs(k) * 10 * kS, b), Status::Ok);
    return b;
  };
}

TEST(LqrSchedule, PredictedFieldIsTheOnboardModelInTheOrbitFrame) {
  Models m;
  adcs::math::Vec3f b_O;
  ASSERT_EQ(m.est.predict_field_O_T(kS, b_O), Status::Ok);
  // Same instant as the models' step: dcm_ON(r, v) b_N of the estimator's own outputs (float).
  const auto o = adcs::est::dcm_ON<float>(m.est.model_r_N_km(), m.est.model_v_N_km_s());
  ASSERT_TRUE(o.ok());
  const adcs::math::Vec3f ref = o.value() * m.est.model_field_N_nT() * 1e-9F;
  EXPECT_LT((b_O - ref).norm(), 1e-3F * ref.norm());
  // 630 km: |b| between 18 and 55 uT (IGRF range at that altitude).
  EXPECT_GT(b_O.norm(), 18e-6F);
  EXPECT_LT(b_O.norm(), 55e-6F);
  // Half an orbit later the field in O has turned (dipole-like: about 2 × the orbit angle).
  adcs::math::Vec3f b_half;
  ASSERT_EQ(m.est.predict_field_O_T(kS + 2915 * kS, b_half), Status::Ok);
  EXPECT_LT(b_O.normalized().dot(b_half.normalized()), 0.7F);
  adcs::fw::EstimationTask none;
  EXPECT_EQ(none.predict_field_O_T(kS, b_O), Status::NotReady);
}

TEST(LqrSchedule, ConfigureChecksTheHorizonAndWeights) {
  adcs::fw::LqrSchedule s;
  EXPECT_EQ(s.configure(cp::LqrConfig::designed(), kInertia), Status::Ok);
  cp::LqrConfig lc = cp::LqrConfig::designed();
  lc.horizon_steps = adcs::fw::kLqrPredictionSteps + 1;
  EXPECT_EQ(s.configure(lc, kInertia), Status::InvalidArgument);
  lc = cp::LqrConfig::designed();
  lc.q_theta = 0.0F;
  EXPECT_EQ(s.configure(lc, kInertia), Status::InvalidArgument);
  EXPECT_EQ(s.configure(cp::LqrConfig::designed(), adcs::math::Vec3f(0.0022F, 0.0F, 0.0017F)),
            Status::InvalidArgument);
  EXPECT_EQ(s.config().q_theta, cp::LqrConfig::designed().q_theta);  // the refused ones changed nothing
}

TEST(LqrSchedule, TablesStartAfterTheLeadAndFollowWithoutGap) {
  Models m;
  adcs::fw::LqrSchedule s;
  ASSERT_EQ(s.configure(cp::LqrConfig::designed(), kInertia), Status::Ok);
  // 300 samples at 4 per step (75 steps), the sweep, one step of margin.
  EXPECT_EQ(s.lead_us(), 77 * static_cast<std::int64_t>(kS));
  const TimeUs t_first = kS;
  const TimeUs t0 = t_first + TimeUs(s.lead_us());
  TimeUs first_gain = 0;
  for (TimeUs t = t_first; t <= t_first + 1000 * kS; t += kS) {
    s.step(t, m.est, adcs::math::Quatf{});
    const cp::LqrGainTable* tab = s.table(t);
    if (tab == nullptr) {
      ASSERT_EQ(first_gain, 0U) << "gap in the gains at t = " << t;  // no gap once started
      continue;
    }
    if (first_gain == 0) first_gain = t;
    ASSERT_NE(cp::lqr_gain_at(*tab, t), nullptr);
  }
  EXPECT_EQ(first_gain, t0);
  // Tables at t0, t0 + 160 s, …: six started by t0 + 800 s, all swept (no failure).
  EXPECT_EQ(s.telemetry().failures, 0U);
  EXPECT_GE(s.telemetry().tables, 6U);
  EXPECT_EQ(s.table(t_first + 1000 * kS)->t0_us, t0 + 5 * 160 * kS);
}

TEST(LqrSchedule, GainsAreOneSweepAlongThePrediction) {
  Models m;
  adcs::fw::LqrSchedule s;
  const cp::LqrConfig lc = cp::LqrConfig::designed();
  ASSERT_EQ(s.configure(lc, kInertia), Status::Ok);
  const TimeUs t0 = kS + TimeUs(s.lead_us());
  for (TimeUs t = kS; t <= t0; t += kS) s.step(t, m.est, adcs::math::Quatf{});
  const cp::LqrGainTable* tab = s.table(t0);
  ASSERT_NE(tab, nullptr);
  cp::LqrGainTable direct;
  const auto field = predicted_field(m, t0);
  ASSERT_EQ(cp::lqr_sweep(lc, kInertia, t0, field, direct), Status::Ok);
  for (int k = 0; k < cp::kLqrGainSlots; ++k) {
    EXPECT_EQ((tab->K[k] - direct.K[k]).norm(), 0.0F) << "slot " << k;  // same arithmetic, same bits
  }
  // The gains vary along the orbit (the field turns): the first and last slots differ.
  EXPECT_GT((tab->K[0] - tab->K[cp::kLqrGainSlots - 1]).norm(), 0.05F * tab->K[0].norm());
}

// Capture: a table is swept about lqr_waypoint of the attitude passed at the sweep step.
TEST(LqrSchedule, TablesAreSweptAboutTheWaypointOfTheBody) {
  Models m;
  adcs::fw::LqrSchedule s;
  const cp::LqrConfig lc = cp::LqrConfig::designed();
  ASSERT_EQ(s.configure(lc, kInertia), Status::Ok);
  const adcs::math::Quatf q_BO = adcs::math::from_axis_angle<float>(adcs::math::Vec3f(0.0F, 1.0F, 0.0F), 1.5708F);
  const TimeUs t0 = kS + TimeUs(s.lead_us());
  for (TimeUs t = kS; t <= t0; t += kS) s.step(t, m.est, q_BO);
  const cp::LqrGainTable* tab = s.table(t0);
  ASSERT_NE(tab, nullptr);
  const adcs::math::Quatf q_WO = cp::lqr_waypoint(q_BO, lc.waypoint_step_rad);
  EXPECT_NEAR(adcs::math::angle_between(tab->q_WO, adcs::math::Quatf{}), 1.5708F - lc.waypoint_step_rad, 1e-4F);
  cp::LqrGainTable direct;
  const auto field = predicted_field(m, t0);
  ASSERT_EQ(cp::lqr_sweep(lc, kInertia, t0, field, direct, q_WO), Status::Ok);
  EXPECT_EQ((tab->K[0] - direct.K[0]).norm(), 0.0F);
  ASSERT_EQ(cp::lqr_sweep(lc, kInertia, t0, field, direct), Status::Ok);  // about nadir: other gains
  EXPECT_GT((tab->K[0] - direct.K[0]).norm(), 0.05F * direct.K[0].norm());
}

TEST(LqrSchedule, NoModelsNoTables) {
  adcs::fw::EstimationTask est;  // not configured
  adcs::fw::LqrSchedule s;
  ASSERT_EQ(s.configure(cp::LqrConfig::designed(), kInertia), Status::Ok);
  for (TimeUs t = kS; t <= 200 * kS; t += kS) s.step(t, est, adcs::math::Quatf{});
  EXPECT_EQ(s.table(200 * kS), nullptr);
  EXPECT_EQ(s.telemetry().tables, 0U);
  EXPECT_EQ(s.telemetry().failures, 200U);  // each step tries again
}

}  // namespace
