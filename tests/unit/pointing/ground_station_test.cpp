// Ground-station reference: elevation and line of sight against ERFA (elevation_oracle.hpp,
// scripts/oracle_pointing_elevation.py), the elevation mask, and finite differences of the
// attitude and rate along a pass.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/pointing/boresight.hpp"
#include "control/pointing/ground_station.hpp"
#include "tests/unit/pointing/elevation_oracle.hpp"
#include "tests/unit/pointing/orbit_helpers.hpp"

namespace adcs::control::pointing {
namespace {

GroundStationReference make(int site, float mask_deg) {
  GroundStationReference g;
  EXPECT_EQ(g.configure(site == 0 ? GroundSite::aalborg(mask_deg) : GroundSite::nuuk(mask_deg)),
            Status::Ok);
  return g;
}

TEST(GroundStation, ElevationAndLineOfSightMatchErfa) {
  for (const auto& c : oracle::kElevationCases) {
    const GroundStationReference g = make(c.site, 10.0F);
    NavInput n;
    n.r_N_km = math::Vec3d(c.r_N_km[0], c.r_N_km[1], c.r_N_km[2]).cast<float>();
    // velocity along a circular-orbit direction ⊥ r (any ⊥ direction defines y_R).
    n.v_N_km_s = n.r_N_km.cross(math::Vec3f::UnitZ()).normalized() * 7.5F;
    n.gmst_rad = static_cast<float>(c.gmst_rad);
    n.valid = true;
    const StampedReference ref = g.evaluate(n);
    const double el_deg = static_cast<double>(ref.value.elevation_rad) * 180 / M_PI;
    // float asin near 90° loses ~0.03°; elsewhere 0.01°.
    EXPECT_NEAR(el_deg, c.el_deg, c.el_deg > 89 ? 0.06 : 0.01) << c.site << " " << c.gmst_rad;
    EXPECT_EQ(ref.valid, c.el_deg >= 10.0) << c.el_deg;
    if (ref.valid) {
      const math::Vec3d los(c.los_N[0], c.los_N[1], c.los_N[2]);
      const math::Vec3d z = math::rotate(ref.value.q_RN.cast<double>(), los);
      EXPECT_NEAR(z.z(), 1.0, 1e-6) << "line of sight is +z_R";
    }
  }
}

/// The 7.13° case over Aalborg (below the 10° mask).
NavInput low_pass_nav() {
  const auto& c = oracle::kElevationCases[4];
  NavInput n;
  n.r_N_km = math::Vec3d(c.r_N_km[0], c.r_N_km[1], c.r_N_km[2]).cast<float>();
  n.v_N_km_s = math::Vec3f(0, 7.5F, 0);
  n.gmst_rad = static_cast<float>(c.gmst_rad);
  n.valid = true;
  return n;
}

TEST(GroundStation, MaskBoundary) {
  NavInput n = low_pass_nav();
  EXPECT_FALSE(make(0, 10.0F).evaluate(n).valid);
  EXPECT_FALSE(make(0, 7.2F).evaluate(n).valid);
  EXPECT_TRUE(make(0, 7.0F).evaluate(n).valid);
  n.valid = false;
  EXPECT_FALSE(make(0, 0.0F).evaluate(n).valid);
  GroundStationReference unconfigured;
  n.valid = true;
  EXPECT_FALSE(unconfigured.evaluate(n).valid);
  GroundStationReference bad;
  EXPECT_EQ(bad.configure(GroundSite{2.0F, 0.0F, 0.0F, 0.0F}), Status::InvalidArgument);
}

TEST(GroundStation, RateAndRateDerivativeMatchFiniteDifferences) {
  // Circular 630 km, 98° orbit; start where the satellite passes near Aalborg.
  const auto& c = oracle::kElevationCases[1];  // 33° elevation
  const math::Vec3d r0(c.r_N_km[0], c.r_N_km[1], c.r_N_km[2]);
  const math::Vec3d v0 = r0.cross(math::Vec3d::UnitZ()).cross(r0).normalized() *
                         std::sqrt(398600.4418 / r0.norm());
  const testing::State s0{r0, v0};
  const GroundStationReference g = make(0, 0.0F);
  const double we = 7.292115146706979e-5, dt = 1.0;
  auto at = [&](double t) {
    return g.evaluate(testing::nav_of(testing::propagate(s0, t), c.gmst_rad + we * t));
  };
  const StampedReference ref = at(0.0), rp = at(dt), rm = at(-dt);
  ASSERT_TRUE(ref.valid && rp.valid && rm.valid);
  const math::Vec3d w_fd = testing::fd_rate(rm.value.q_RN, rp.value.q_RN, dt);
  const math::Vec3d w = ref.value.omega_RN_R.cast<double>();
  EXPECT_GT(w.norm(), 3e-3);  // a pass turns the frame faster than the orbit rate
  EXPECT_LT((w_fd - w).norm(), 2e-6) << w_fd.transpose() << " vs " << w.transpose();
  const StampedReference a = at(5.0), b = at(-5.0);
  const math::Vec3d wdot_fd = (a.value.omega_RN_R - b.value.omega_RN_R).cast<double>() / 10.0;
  const math::Vec3d wdot = ref.value.omega_dot_RN_R.cast<double>();
  EXPECT_GT(wdot.norm(), 1e-7);
  EXPECT_LT((wdot_fd - wdot).norm(), 0.02 * wdot.norm() + 2e-8)
      << wdot_fd.transpose() << " vs " << wdot.transpose();
}

// Pre-pass evaluation below the mask, and the boresight reference (boresight.hpp): random
// body attitudes and references, swing–twist against the direct angle between z_B and z_R.
TEST(GroundStation, PrePassLimitAndBoresightReference) {
  NavInput n = low_pass_nav();
  const GroundStationReference g = make(0, 10.0F);
  EXPECT_FALSE(g.evaluate(n).valid);                          // below the 10° mask
  EXPECT_TRUE(g.evaluate(n, math::deg2rad(-30.0F)).valid);    // the pre-pass limit
  EXPECT_FALSE(g.evaluate(n, math::deg2rad(7.2F)).valid);
  std::mt19937 rng(3);
  std::normal_distribution<float> n01(0.0F, 1.0F);
  for (int k = 0; k < 200; ++k) {
    StampedReference ref;
    ref.value.q_RN = math::normalized(math::Quatf{n01(rng), n01(rng), n01(rng), n01(rng)});
    ref.value.omega_RN_R = math::Vec3f(n01(rng), n01(rng), n01(rng)) * 1e-3F;
    ref.valid = true;
    const math::Quatf q_BN = math::normalized(math::Quatf{n01(rng), n01(rng), n01(rng), n01(rng)});
    const StampedReference b = boresight_reference(ref, q_BN);
    ASSERT_TRUE(b.valid);
    // z_R unchanged in N; the error has no twist; its angle is the angle between z_B and z_R.
    const math::Vec3f zR = math::rotate(math::inverse(ref.value.q_RN), math::Vec3f::UnitZ());
    const math::Vec3f zR2 = math::rotate(math::inverse(b.value.q_RN), math::Vec3f::UnitZ());
    const math::Vec3f zB = math::rotate(math::inverse(q_BN), math::Vec3f::UnitZ());
    EXPECT_LT((zR - zR2).norm(), 1e-5F);
    const math::Quatf e = math::attitude_error(q_BN, b.value.q_RN);
    EXPECT_NEAR(e.z, 0.0F, 1e-5F);
    const float angle = 2.0F * std::atan2(e.vec().norm(), std::abs(e.w));
    EXPECT_NEAR(angle, std::acos(std::fmax(-1.0F, std::fmin(1.0F, zB.dot(zR)))), 2e-3F);
    // The rate is the same vector, in R' components.
    const math::Vec3f w_N = math::rotate(math::inverse(ref.value.q_RN), ref.value.omega_RN_R);
    const math::Vec3f w_N2 = math::rotate(math::inverse(b.value.q_RN), b.value.omega_RN_R);
    EXPECT_LT((w_N - w_N2).norm(), 1e-8F);
  }
  StampedReference none;
  EXPECT_FALSE(boresight_reference(none, math::Quatf()).valid);
}

}  // namespace
}  // namespace adcs::control::pointing
