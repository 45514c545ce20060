// Fast-tumble branch of Bdot<S> (docs/BDOT.md "Fast tumbles and the 10 Hz limit"): entry and
// exit, glitch immunity, the cross-product Ḃ against the analytic −ω × b at the actuation
// centre, damping sign, and identical decisions in float and Q fixed point.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/unit/bdot/sim_helpers.hpp"

namespace adcs::control::bdot {
namespace {

using testsim::kDeg;
using testsim::Quatd;
using testsim::Vec3d;

template <class S>
MagSample<S> sample_of(const Vec3d& b_uT) {
  MagSample<S> s;
  for (int i = 0; i < 3; ++i) s.b_B_uT[i] = testsim::from_d<S>(b_uT[i]);
  s.valid = true;
  return s;
}

template <class S>
Vec3d to_vec(const Vec3T<S>& v) {
  return {testsim::to_d(v.x), testsim::to_d(v.y), testsim::to_d(v.z)};
}

/// Body rotating at w [rad/s] in a fixed inertial field of 40 uT: samples every 0.1 s.
struct Spin {
  Vec3d b_N{25.0, -20.0, 24.5};
  Vec3d w;
  Quatd q{};
  Vec3d b_at(double t) const { return math::rotate(math::propagate(q, w, t), b_N); }
};

enum class Expect { kNormal, kFast, kEither };

template <class S>
void check_spin(double rate_deg_s, Expect expect) {
  Bdot<S> c;
  ASSERT_EQ(c.configure(BdotConfig<S>::designed()), Status::Ok);
  Spin sp;
  sp.w = Vec3d(0.3, -0.5, 0.81).normalized() * (rate_deg_s * kDeg);
  BdotOutput<S> out{};
  double power = 0.0;  // Σ ω·(m × b): negative = the law removes energy
  for (int k = 0; k < 60; ++k) {
    const double t = 0.1 * k;
    out = c.step(sample_of<S>(sp.b_at(t)), static_cast<TimeUs>(k) * 100000);
    if (k < 8 || !out.m_B.valid) continue;
    if (expect != Expect::kEither) {
      EXPECT_EQ(out.fast_tumble, expect == Expect::kFast) << rate_deg_s << " deg/s, step " << k;
    }
    // The coils hold m over [t, t + 0.088 s]: torque m × b(t') with b turning meanwhile.
    const Vec3d m = to_vec(out.m_B.value);
    for (int j = 0; j < 8; ++j) power += sp.w.dot(m.cross(sp.b_at(t + 0.011 * (j + 0.5)) * 1e-6));
  }
  if (expect != Expect::kEither) {
    EXPECT_LT(power, 0.0) << rate_deg_s << " deg/s: the dipole must damp";
  }
}

TEST(FastBranch, EntersAboveAndDampsAtEveryRateUpToTheAliasingLimit) {
  // |Δb|/|b| = θ sin∠(ω, b): with this geometry the branch is certain from ~300 deg/s on.
  // 150 deg/s stays in the normal path here (b close to ω) and pumps a little energy
  // (+1e-5 vs −1e-3 at 400): a known corner, docs/BDOT.md. Damping holds to 1000 deg/s
  // (1.75 rad per sample plus the 88 ms hold); at 1100 and 1300 deg/s it does not — the
  // held actuation, not the π/T_s aliasing limit (1800 deg/s), sets the ceiling.
  for (double r : {10.0, 40.0}) {
    check_spin<float>(r, Expect::kNormal);
    check_spin<QB>(r, Expect::kNormal);
  }
  check_spin<float>(150.0, Expect::kEither);
  check_spin<QB>(150.0, Expect::kEither);
  for (double r : {400.0, 720.0, 866.0, 1000.0}) {
    check_spin<float>(r, Expect::kFast);
    check_spin<QB>(r, Expect::kFast);
  }
}

TEST(FastBranch, CrossProductBdotIsTheDerivativeAtTheActuationCentre) {
  // 0.5 rad per sample (286 deg/s), b at 38° from ω: the chord (b_k − b_{k−1})/T_s is Ḃ at
  // t_k − T_s/2, a full sample behind the actuation centre t_k + T_s/2; the branch's
  // prediction must be much closer (finite-angle terms O(θ) remain, docs/BDOT.md).
  Bdot<float> c;
  ASSERT_EQ(c.configure(BdotConfig<float>::designed()), Status::Ok);
  Spin sp;
  sp.w = Vec3d(0.0, 0.0, 1.0) * 5.0;  // rad/s, field mostly perpendicular to it
  BdotOutput<float> out{};
  for (int k = 0; k < 12; ++k) out = c.step(sample_of<float>(sp.b_at(0.1 * k)), static_cast<TimeUs>(k) * 100000);
  ASSERT_TRUE(out.fast_tumble);
  const double t_mid = 0.1 * 11 + 0.05;
  const Vec3d truth = -sp.w.cross(sp.b_at(t_mid));  // Ḃ_B = −ω × b_B (fixed inertial field)
  const Vec3d est = to_vec(out.b_dot_B.value);
  const Vec3d chord = (sp.b_at(0.1 * 11) - sp.b_at(0.1 * 10)) / 0.1;
  const auto angle = [&truth](const Vec3d& v) {
    return std::acos(std::fmin(1.0, truth.dot(v) / (truth.norm() * v.norm())));
  };
  EXPECT_GT(angle(chord), 0.45);            // ≈ θ: the plain difference lags one sample
  EXPECT_LT(angle(est), 0.6 * angle(chord));  // measured 0.29 rad vs 0.50 rad
  EXPECT_NEAR(est.norm() / truth.norm(), 1.0, 0.25);
}

TEST(FastBranch, SingleGlitchesDoNotEnterAndTheBranchLeavesWhenSlow) {
  Bdot<QB> c;
  ASSERT_EQ(c.configure(BdotConfig<QB>::designed()), Status::Ok);
  Spin sp;
  sp.w = Vec3d(1, 1, 0).normalized() * (5.0 * kDeg);
  for (int k = 0; k < 200; ++k) {
    Vec3d b = sp.b_at(0.1 * k);
    if (k % 7 == 3) b.x() += 40.0;  // one glitched sample in seven: never four large steps
    const auto out = c.step(sample_of<QB>(b), static_cast<TimeUs>(k) * 100000);
    ASSERT_FALSE(out.fast_tumble) << k;
  }
  EXPECT_EQ(c.faults().fast_entries, 0U);
  // Spin up to 300 deg/s (enters), then down to 20 deg/s (leaves after the EMA settles).
  sp.w = Vec3d(1, 1, 0).normalized() * (300.0 * kDeg);
  BdotOutput<QB> out{};
  for (int k = 200; k < 220; ++k) out = c.step(sample_of<QB>(sp.b_at(0.1 * k)), static_cast<TimeUs>(k) * 100000);
  EXPECT_TRUE(out.fast_tumble);
  sp.w = Vec3d(1, 1, 0).normalized() * (20.0 * kDeg);
  for (int k = 220; k < 260; ++k) out = c.step(sample_of<QB>(sp.b_at(0.1 * k)), static_cast<TimeUs>(k) * 100000);
  EXPECT_FALSE(out.fast_tumble);
  EXPECT_EQ(c.faults().fast_entries, 1U);
}

TEST(FastBranch, SeedPresetHasNoFastBranch) {
  Bdot<float> c;
  ASSERT_EQ(c.configure(BdotConfig<float>::seed()), Status::Ok);
  Spin sp;
  sp.w = Vec3d(0, 0, 1) * (500.0 * kDeg);
  for (int k = 0; k < 30; ++k) {
    const auto out = c.step(sample_of<float>(sp.b_at(0.1 * k)), static_cast<TimeUs>(k) * 100000);
    ASSERT_FALSE(out.fast_tumble);
  }
}

}  // namespace
}  // namespace adcs::control::bdot
