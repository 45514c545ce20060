// Six-face sun vectors (photodiodes / solar cells): exact recovery on cosine-law inputs, the
// 85° cut, noise statistics against the linear error prediction, temperature correction.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "estimation/sunsensor/albedo_pipeline.hpp"
#include "host_sim/devices/sun_sensors.hpp"
#include "tests/support/verify.hpp"
#include "tests/unit/sunsensor/test_util.hpp"

namespace {

using namespace adcs;
using namespace adcs::est::sun;
using adcs::test_sun::angle_f;
using adcs::test_sun::fibonacci;
using math::Vec3d;

constexpr double kCut = 0.08715574274765817;  // cos 85°

void cosine_law(const Vec3d& s, float (&c)[kFaces]) {
  for (int f = 0; f < kFaces; ++f) {
    const double x = face_normal_B(f).cast<double>().dot(s);
    c[f] = static_cast<float>(x > kCut ? x : 0.0);  // seed 000 §3.8 model with the 85° cut
  }
}

SixFaceConfig no_fix() {
  SixFaceConfig cfg;
  cfg.unit_norm_fix = false;
  return cfg;
}

TEST(SixFace, ExactRecoveryNoiseFree) {
  const SixFaceAlgo algos[] = {SixFaceAlgo::ThreeLargest, SixFaceAlgo::Standard, SixFaceAlgo::MaxCurrent};
  for (SixFaceAlgo a : algos) {
    for (bool fix : {false, true}) {
      SixFaceConfig cfg;
      cfg.unit_norm_fix = fix;
      double worst = 0.0;
      int n = 0;
      for (int k = 0; k < 5000; ++k) {
        const Vec3d s = fibonacci(k, 5000);
        if (s.cwiseAbs().minCoeff() < 0.1) continue;  // every face pair well above the cut
        float c[kFaces];
        cosine_law(s, c);
        const SunVectorMeas m = sun_six(cfg, a, c);
        ASSERT_EQ(m.flag, SunFlag::Ok);
        EXPECT_EQ(m.n_lit, 3);
        worst = std::max(worst, angle_f(m.s_B, s));
        ++n;
      }
      EXPECT_GT(n, 3000);
      EXPECT_LT(worst, 2e-6) << "algo " << static_cast<int>(a) << " fix " << fix;  // float rounding
    }
  }
}

// Beyond 85° the component is cut to 0 (seed 000 §3.8): the error is the angle of the cut
// components, at most asin(cos 85°) = 5° for one and acos(sqrt(1 − 2 cos² 85°)) = 7.07° for
// two (near a face normal), and it is reached.
TEST(SixFace, CutoffAt85DegBoundsTheError) {
  SixFaceConfig cfg = no_fix();
  cfg.min_lit = 1;  // measure the cut itself, also where only one face is left
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3d s = fibonacci(k, 20000);
    float c[kFaces];
    cosine_law(s, c);
    const SunVectorMeas m = sun_max_current(cfg, c);
    ASSERT_EQ(m.flag, SunFlag::Ok);
    const double e = angle_f(m.s_B, s);
    Vec3d kept = s;
    for (int a = 0; a < 3; ++a) {
      const bool lit = std::fabs(s[a]) > kCut && static_cast<float>(std::fabs(s[a])) > cfg.lit_cos;
      kept[a] = lit ? s[a] : 0.0;
    }
    EXPECT_NEAR(e, std::acos(std::min(1.0, kept.norm())), 2e-5);  // oracle: the cut components alone
    worst = std::max(worst, e);
  }
  const double bound = std::acos(std::sqrt(1.0 - 2.0 * kCut * kCut));
  EXPECT_LE(worst, bound + 1e-5);
  EXPECT_GT(worst, math::deg2rad(6.0));
  adcs::test::report("G.sun.cutoff85_max_err_deg", math::rad2deg(worst), "deg", "<= 7.07 (two cut components)",
                     worst <= bound + 1e-5);
}

// Independent per-face current noise σ: the error of ŝ = v/|v| is (I − ŝŝᵀ) δv, 2 degrees of
// freedom, so E[angle²] = 2 σ² (first order, |v| = 1). Seed 001 §4.6.2 gives 3.33° per angle:
// σ = sin 3.33° per axis.
TEST(SixFace, NoiseStatisticsMatchLinearPrediction) {
  const double sigma = std::sin(math::deg2rad(3.33));
  std::mt19937_64 eng(7);
  std::normal_distribution<double> nd(0.0, sigma);
  std::vector<double> e_plain, e_fix;
  SixFaceConfig fix;
  fix.unit_norm_fix = true;
  const SixFaceConfig plain = no_fix();
  const int n = adcs::test::scaled(20000, 200000);
  for (int k = 0; k < n; ++k) {
    const Vec3d s = fibonacci(k % 4999, 4999);
    if (s.cwiseAbs().minCoeff() < 0.3) continue;  // all three axes far from the cut
    float c[kFaces];
    cosine_law(s, c);
    for (float& x : c) x = x > 0.0f ? static_cast<float>(x + nd(eng)) : x;
    const SunVectorMeas a = sun_max_current(plain, c);
    const SunVectorMeas b = sun_max_current(fix, c);
    if (a.flag != SunFlag::Ok || b.flag != SunFlag::Ok) continue;
    e_plain.push_back(angle_f(a.s_B, s));
    e_fix.push_back(angle_f(b.s_B, s));
  }
  const double pred = std::sqrt(2.0) * sigma;
  const double rms_plain = adcs::test_sun::rms(e_plain), rms_fix = adcs::test_sun::rms(e_fix);
  EXPECT_NEAR(rms_plain / pred, 1.0, 0.05);
  // Finding: with equal additive noise on every face the seed's unit-norm fix is worse, it
  // maps the noise of the two large components into the small one (docs/SUNSENSOR_RATE.md).
  EXPECT_GT(rms_fix, rms_plain);
  adcs::test::report("G.sun.noise_rms_deg", math::rad2deg(rms_plain), "deg", "sqrt2*sigma = 4.71 +-5%",
                     std::fabs(rms_plain / pred - 1.0) < 0.05);
  adcs::test::report("G.sun.noise_rms_unitnormfix_deg", math::rad2deg(rms_fix), "deg", "info (> plain)", rms_fix > rms_plain);
}

// The unit-norm fix does help where the small component is biased (cosine-law deviation or
// albedo on one face): a 0.05 bias on the smallest face is removed.
TEST(SixFace, UnitNormFixRemovesBiasOnSmallestComponent) {
  const Vec3d s = Vec3d(0.8, 0.5, 0.2).normalized();
  float c[kFaces];
  cosine_law(s, c);
  c[4] += 0.05f;  // +z face
  SixFaceConfig fix;
  fix.unit_norm_fix = true;
  const double e_fix = angle_f(sun_max_current(fix, c).s_B, s);
  const double e_plain = angle_f(sun_max_current(no_fix(), c).s_B, s);
  EXPECT_LT(e_fix, 0.2 * e_plain);
  EXPECT_GT(e_plain, math::deg2rad(2.0));
}

TEST(SixFace, ThreeLargestWithOppositePairFallsBackToMaxCurrent) {
  float c[kFaces] = {0.9f, 0.5f, 0.3f, 0.0f, 0.2f, 0.0f};  // −x glows with albedo
  const SixFaceConfig cfg = no_fix();
  const SunVectorMeas a = sun_three_largest(cfg, c);
  const SunVectorMeas b = sun_max_current(cfg, c);
  ASSERT_EQ(a.flag, SunFlag::Ok);
  EXPECT_LT((a.s_B - b.s_B).norm(), 1e-7f);
  EXPECT_NEAR(a.s_B.y() / a.s_B.x(), 0.3f / 0.9f, 1e-6f);
}

TEST(SixFace, Flags) {
  const SixFaceConfig cfg = no_fix();
  float dark[kFaces] = {0.01f, 0.02f, 0.0f, 0.05f, 0.0f, 0.0f};
  EXPECT_EQ(sun_max_current(cfg, dark).flag, SunFlag::Eclipse);
  float one[kFaces] = {0.99f, 0.0f, 0.05f, 0.0f, 0.0f, 0.0f};
  EXPECT_EQ(sun_max_current(cfg, one).flag, SunFlag::TooFewLit);
  EXPECT_FALSE(stamp(sun_max_current(cfg, one), 5).valid);
  float ok[kFaces] = {0.7f, 0.0f, 0.7f, 0.0f, 0.0f, 0.0f};
  const SunEstimate e = stamp(sun_max_current(cfg, ok), 1234);
  EXPECT_TRUE(e.valid);
  EXPECT_EQ(e.t_us, 1234u);
  ChannelCal cal[kFaces];
  for (auto& x : cal) x = ChannelCal{170e-6f, 1.7e-6f, 0.0f, 28.0f, 200e-6f};
  const float i[kFaces] = {210e-6f, 0, 50e-6f, 0, 0, 0};
  const float t[kFaces] = {28, 28, 28, 28, 28, 28};
  float cc[kFaces];
  EXPECT_TRUE(normalise_faces(cal, i, t, TempModel::Proportional, cc));
  EXPECT_NEAR(cc[2], (50e-6f - 1.7e-6f) / 170e-6f, 1e-6f);  // dark current subtracted
}

// Temperature: the device model (host_sim/devices) scales the current by 1 + k (T − T_ref).
// The proportional correction inverts it exactly; the seed's additive form only at α = 0.
TEST(SixFace, TemperatureCorrection) {
  sim::SunSensorParams sp;
  sim::CurrentSensorParams p = sp.photodiode;
  p.sigma_A = 0.0;
  ChannelCal cal{static_cast<float>(p.i_max_A), static_cast<float>(p.i_dark_A), static_cast<float>(p.di_dT_A_K),
                 static_cast<float>(p.t_ref_C), 1.0f};
  sim::DeviceTruth truth;
  truth.sun_irradiance = p.e_cal_W_m2;
  double worst_prop = 0.0, worst_none = 0.0, worst_add = 0.0;
  for (double t_C = -40.0; t_C <= 80.0; t_C += 10.0) {
    for (double ang = 0.0; ang < 80.0; ang += 10.0) {
      const Vec3d n(1, 0, 0);
      truth.sHat_B = Vec3d(std::cos(math::deg2rad(ang)), std::sin(math::deg2rad(ang)), 0);
      const float i = static_cast<float>(sim::sensor_current(p, n, truth, t_C));
      const double truth_c = std::cos(math::deg2rad(ang));
      worst_prop = std::max(worst_prop, std::fabs(normalise_current(cal, i, static_cast<float>(t_C), TempModel::Proportional).c - truth_c));
      worst_add = std::max(worst_add, std::fabs(normalise_current(cal, i, static_cast<float>(t_C), TempModel::Additive).c - truth_c));
      worst_none = std::max(worst_none, std::fabs(normalise_current(cal, i, static_cast<float>(p.t_ref_C), TempModel::Proportional).c - truth_c));
      if (ang == 0.0) {
        EXPECT_NEAR(normalise_current(cal, i, static_cast<float>(t_C), TempModel::Additive).c, 1.0, 2e-6);
      }
    }
  }
  const double k68 = p.di_dT_A_K / p.i_max_A * 68.0;  // |−40 − 28| °C
  EXPECT_LT(worst_prop, 2e-6);
  EXPECT_NEAR(worst_none, k68, 0.01 * k68);             // uncorrected: the full gain change
  EXPECT_GT(worst_add, 1e-3);
  EXPECT_LT(worst_add, worst_none);
  adcs::test::report("G.sun.tempcorr_residual", worst_prop, "-", "< 2e-6 (uncorrected 0.033)", worst_prop < 2e-6);
}

}  // namespace

namespace {

TEST(SixFace, PerAxisVarianceFromTheLitFaces) {
  // Three lit faces: every axis the component noise σ²; an axis beyond the 85° cut (set to 0)
  // adds the cut interval (−cos 85°, cos 85°) as a uniform variance cos²85°/3.
  const SixFaceConfig cfg = no_fix();
  const double s2 = static_cast<double>(cfg.component_sigma) * static_cast<double>(cfg.component_sigma);
  float c3[kFaces];
  cosine_law(Vec3d(0.6, -0.48, 0.64).normalized(), c3);
  const SunVectorMeas m3 = sun_three_largest(cfg, c3);
  ASSERT_EQ(m3.flag, SunFlag::Ok);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(m3.var_B[a], s2, 1e-9) << a;
  float c2[kFaces];
  cosine_law(Vec3d(0.8, 0.05, 0.6).normalized(), c2);  // y at 87°: cut
  const SunVectorMeas m2 = sun_three_largest(cfg, c2);
  ASSERT_EQ(m2.flag, SunFlag::Ok);
  EXPECT_EQ(m2.n_lit, 2);
  EXPECT_NEAR(m2.var_B[1], s2 + kCut * kCut / 3.0, 1e-7);
  EXPECT_NEAR(m2.var_B[0], s2, 1e-9);
  EXPECT_NEAR(m2.var_B[2], s2, 1e-9);
  // the declared variance covers the actual cut error (|Δs_y| ≤ 0.05 here)
  EXPECT_LT(std::fabs(m2.s_B.y() - 0.05 / Vec3d(0.8, 0.05, 0.6).norm()), 3.0 * std::sqrt(m2.var_B[1]));
}

}  // namespace
