// Residual-dipole RLS (estimation/attitude/residual_dipole.hpp, Eq. (1)) against a synthetic
// truth: torque samples τ_k = m_res × b_k (+ white noise) for a named dipole and a field that
// turns in B as in nadir pointing on the 98° orbit (twice per orbit, |b| 20–45 µT).
// Reference: m_res = (0.4, −0.3, 0.4) mA m² (the pointing_nadir.toml test case, inside the
// Monte Carlo's ±0.5 mA m² per axis).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "estimation/attitude/residual_dipole.hpp"

namespace {

using adcs::est::ResidualDipoleConfig;
using adcs::est::ResidualDipoleRls;
using adcs::math::Vec3f;

constexpr float kOrbit_s = 5830.7F;               // AAUSAT-II orbit period
const Vec3f kMres_Am2(4e-4F, -3e-4F, 4e-4F);      // reference residual dipole

// Field in B [µT] at t: the dipole field of a polar orbit seen from the orbit frame turns by
// 2u in the orbit plane (x–z) with |b| from 22 to 44 µT, plus a small cross-track part.
Vec3f field_uT(float t) {
  const float u = 2.0F * 3.14159265F * t / kOrbit_s;
  return Vec3f(22.0F * std::cos(u), 3.0F * std::sin(0.5F * u), 44.0F * std::sin(u));
}

Vec3f torque_nNm(const Vec3f& m_Am2, const Vec3f& b_uT) { return (m_Am2 * 1e3F).cross(b_uT); }

TEST(ResidualDipole, NoiseFreeRecoversTheDipoleWithinAnOrbit) {
  ResidualDipoleRls rls;
  int converged_at = -1;
  for (int k = 0; k < int(kOrbit_s); ++k) {
    const Vec3f b = field_uT(float(k));
    ASSERT_TRUE(rls.update(torque_nNm(kMres_Am2, b), b));
    if (converged_at < 0 && rls.estimate().converged) converged_at = k;
  }
  // Valid needs √trace P = σ_τ √trace A⁻¹ ≤ 0.08 mA m², i.e. with A ≈ N |b|²/2 per axis
  // (|b| ≈ 35 µT) N ≈ 3 · 2 (60 / 0.08)² / 35² ≈ 2800 samples; converged one to two 600-sample
  // windows later.
  ASSERT_GE(converged_at, 2000);
  EXPECT_LE(converged_at, 5600);  // measured 5281: the cross-track field is weak in this history
  EXPECT_NEAR((rls.estimate().m_B - kMres_Am2).norm(), 0.0F, 2e-6F);  // float, exact data
}

TEST(ResidualDipole, NoisySamplesTwoOrbitsWithinTheStatedSigma) {
  // σ_τ = 60 nN m per axis and sample (the configured value; the ADCS2 UKF's rate
  // corrections measured in pointing_nadir.toml are of that order). Steady-state RLS with
  // forgetting λ: σ_m ≈ σ_τ / (|b| √(N_eff k)), N_eff = (1+λ)/(1−λ) ≈ 2e4, k ≈ 0.5 →
  // ≈ 0.02 mA m² per axis. Asserted: error ≤ 0.1 mA m² (25 % of |m_res| = 0.64 mA m²) and
  // ≤ 4 × the reported √trace P, after 2 orbits, for three noise seeds.
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> n(0.0F, 60.0F);
    ResidualDipoleRls rls;
    const int steps = int(2.0F * kOrbit_s);
    for (int k = 0; k < steps; ++k) {
      const Vec3f b = field_uT(float(k));
      (void)rls.update(torque_nNm(kMres_Am2, b) + Vec3f(n(rng), n(rng), n(rng)), b);
    }
    const auto& e = rls.estimate();
    EXPECT_TRUE(e.valid) << seed;
    EXPECT_TRUE(e.converged) << seed;
    const float err = (e.m_B - kMres_Am2).norm();
    EXPECT_LT(err, 1e-4F) << seed;
    EXPECT_LT(err, 4.0F * e.sigma_Am2) << seed;
    EXPECT_GT(e.sigma_Am2, 5e-6F) << seed;   // the covariance is not claiming exactness
    EXPECT_LT(e.sigma_Am2, 8e-5F) << seed;   // the validity bound
  }
}

TEST(ResidualDipole, FixedFieldDirectionNeverValid) {
  // One field direction: the dipole component along b makes no torque (rank-2 information);
  // |b| varying does not help. Two orbits of samples: never valid, never converged.
  ResidualDipoleRls rls;
  const Vec3f dir = Vec3f(0.3F, -0.5F, 0.8F).normalized();
  for (int k = 0; k < int(2.0F * kOrbit_s); ++k) {
    const Vec3f b = dir * (30.0F + 10.0F * std::sin(float(k) * 1e-3F));
    (void)rls.update(torque_nNm(kMres_Am2, b), b);
    ASSERT_FALSE(rls.estimate().valid) << k;
    ASSERT_FALSE(rls.estimate().converged) << k;
  }
}

TEST(ResidualDipole, WeakFieldOutliersAndNonFiniteSkipped) {
  ResidualDipoleRls rls;
  EXPECT_FALSE(rls.update(Vec3f(1.0F, 0.0F, 0.0F), Vec3f(1.0F, 2.0F, 0.0F)));         // |b| < 5 µT
  EXPECT_FALSE(rls.update(Vec3f(3e4F, 0.0F, 0.0F), Vec3f(30.0F, 0.0F, 0.0F)));        // |τ| > 20 000 nN m
  EXPECT_FALSE(rls.update(Vec3f(NAN, 0.0F, 0.0F), Vec3f(30.0F, 0.0F, 0.0F)));
  EXPECT_EQ(rls.estimate().skipped, 3U);
  EXPECT_EQ(rls.estimate().samples, 0U);
  EXPECT_FALSE(rls.estimate().valid);
}

TEST(ResidualDipole, ForgettingTracksAChangedDipole) {
  // The dipole changes (e.g. a payload switched on) after 2 orbits. With λ = 0.9999 the
  // information of the old dipole after N = 2 more orbits weighs λ^N = 0.31 against 1 for the
  // fresh one (same field history), so the estimate sits at 0.31 / 1.31 = 24 % of the change
  // from the fresh value: asserted within 15–30 %.
  ResidualDipoleRls rls;
  const Vec3f m2 = -kMres_Am2;
  for (int k = 0; k < int(4.0F * kOrbit_s); ++k) {
    const Vec3f b = field_uT(float(k));
    (void)rls.update(torque_nNm(k < int(2.0F * kOrbit_s) ? kMres_Am2 : m2, b), b);
  }
  const float frac = (rls.estimate().m_B - m2).norm() / (m2 - kMres_Am2).norm();
  EXPECT_GT(frac, 0.15F);
  EXPECT_LT(frac, 0.30F);
  EXPECT_TRUE(rls.estimate().valid);
}

}  // namespace
