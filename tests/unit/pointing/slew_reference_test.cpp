// Slew reference (control/pointing/slew.hpp): the attitude and rate against finite differences,
// the ramp and the turn angle, the start and invalid inputs, and its axis against the rate of the Aalborg
// reference over the zenith (elevation_oracle.hpp case 0, ERFA).
#include <gtest/gtest.h>

#include <cmath>

#include "control/pointing/ground_station.hpp"
#include "control/pointing/slew.hpp"
#include "tests/unit/pointing/elevation_oracle.hpp"
#include "tests/unit/pointing/orbit_helpers.hpp"

namespace adcs::control::pointing {
namespace {

constexpr float kRate = 0.0130899694F;   // 0.75°/s, the firmware's slew rate
constexpr float kAccel = kRate / 120.0F;  // reached in 120 s, as the firmware

NavInput leo_nav(TimeUs t_us) {
  NavInput n = testing::nav_of({math::Vec3d(7001, 0, 0), math::Vec3d(0, -1.04, 7.43)});
  n.t_us = t_us;
  return n;
}

TEST(SlewReference, StartsAtTheBodyAndTurnsAboutTheOrbitNormal) {
  const Quatf q_BN = math::normalized(Quatf(0.8F, 0.2F, -0.4F, 0.4F));
  const NavInput nav = leo_nav(5'000'000);
  const SlewStart s = slew_start(q_BN, nav, kRate, kAccel);
  ASSERT_TRUE(s.valid);
  const Vec3f h = nav.r_N_km.cross(nav.v_N_km_s).normalized();
  EXPECT_LT((s.axis_N - h).norm(), 1e-6F);
  const StampedReference r0 = slew_reference(s, nav.t_us);
  ASSERT_TRUE(r0.valid);
  EXPECT_LT(math::angle_between(r0.value.q_RN, q_BN), 1e-3F);  // no error at entry
  const double ramp = double(kRate) / double(kAccel);
  for (const double t : {1.0, 60.0, 100.0, 400.0, 3000.0}) {
    const TimeUs tu = nav.t_us + static_cast<TimeUs>(t * 1e6);
    const StampedReference r = slew_reference(s, tu), rp = slew_reference(s, tu + 1'000'000),
                           rm = slew_reference(s, tu - 1'000'000);
    ASSERT_TRUE(r.valid && rp.valid && rm.valid);
    // Rate: central difference of q_RN over ±1 s; along ĥ expressed in R, ramped to 0.75°/s.
    const math::Vec3d w_fd = testing::fd_rate(rm.value.q_RN, rp.value.q_RN, 1.0);
    EXPECT_LT((w_fd - r.value.omega_RN_R.cast<double>()).norm(), 2e-6) << t;
    const float w = t < ramp ? kAccel * float(t) : kRate;
    EXPECT_LT((r.value.omega_RN_R - w * math::rotate(r.value.q_RN, h)).norm(), 1e-6F) << t;
    const math::Vec3d wdot_fd = (rp.value.omega_RN_R - rm.value.omega_RN_R).cast<double>() / 2.0;
    EXPECT_LT((wdot_fd - r.value.omega_dot_RN_R.cast<double>()).norm(), 1e-8) << t;
    EXPECT_EQ(r.value.omega_dot_RN_R.norm() > 0.0F, t < ramp) << t;
    // Turn angle from the start: ½ α t² on the ramp, then ω_max (t − T/2), wrapped to [0, π].
    const double theta = t < ramp ? 0.5 * double(kAccel) * t * t : double(kRate) * (t - 0.5 * ramp);
    const double turn = std::fmod(theta, 2 * M_PI);
    EXPECT_NEAR(math::angle_between(r.value.q_RN.cast<double>(), q_BN.cast<double>()),
                turn > M_PI ? 2 * M_PI - turn : turn, 2e-5)
        << t;
  }
}

TEST(SlewReference, InvalidInputsGiveNoReference) {
  const Quatf q = Quatf::identity();
  const NavInput nav = leo_nav(5'000'000);
  EXPECT_FALSE(slew_reference(slew_start(q, nav, kRate, kAccel), nav.t_us - 1).valid);  // before t0
  EXPECT_FALSE(slew_start(q, nav, -kRate, kAccel).valid);
  EXPECT_FALSE(slew_start(q, nav, std::nanf(""), kAccel).valid);
  EXPECT_FALSE(slew_start(q, nav, kRate, 0.0F).valid);
  EXPECT_FALSE(slew_start(q, nav, kRate, std::nanf("")).valid);
  EXPECT_FALSE(slew_start(Quatf(0.5F, 0.0F, 0.0F, 0.0F), nav, kRate, kAccel).valid);
  NavInput bad = nav;
  bad.valid = false;
  EXPECT_FALSE(slew_start(q, bad, kRate, kAccel).valid);
  bad = nav;
  bad.v_N_km_s = bad.r_N_km;  // r ∥ v: no orbit normal
  EXPECT_FALSE(slew_start(q, bad, kRate, kAccel).valid);
  EXPECT_FALSE(slew_reference(SlewStart{}, nav.t_us).valid);
}

TEST(SlewReference, AxisIsTheTurnOfAZenithPassOverAalborg) {
  // 622 km circular orbit through the zenith of Aalborg (ERFA case, el 90°), northbound as in
  // ground_station_test: the line-of-sight reference's rate, in N, against the slew axis.
  const auto& c = oracle::kElevationCases[0];
  ASSERT_EQ(c.el_deg, 90.0);
  const math::Vec3d r0(c.r_N_km[0], c.r_N_km[1], c.r_N_km[2]);
  const math::Vec3d v0 =
      r0.cross(math::Vec3d::UnitZ()).cross(r0).normalized() * std::sqrt(398600.4418 / r0.norm());
  GroundStationReference g;
  ASSERT_EQ(g.configure(GroundSite::aalborg(10.0F)), Status::Ok);
  NavInput nav = testing::nav_of({r0, v0}, c.gmst_rad);
  const StampedReference pass = g.evaluate(nav);
  ASSERT_TRUE(pass.valid);
  const math::Vec3d w_N = math::rotate(math::inverse(pass.value.q_RN), pass.value.omega_RN_R).cast<double>();
  const SlewStart s = slew_start(Quatf::identity(), nav, kRate, kAccel);
  ASSERT_TRUE(s.valid);
  const double cos_axis = w_N.normalized().dot(s.axis_N.cast<double>());
  std::printf("zenith pass: |w| %.4f deg/s, angle to the slew axis %.2f deg\n", w_N.norm() * 180 / M_PI,
              std::acos(std::fmin(cos_axis, 1.0)) * 180 / M_PI);
  EXPECT_GT(cos_axis, std::cos(5.0 * M_PI / 180));  // same axis and sense, within the Earth's turn
  EXPECT_GT(w_N.norm(), 0.6 * M_PI / 180);           // the pass that needs ~0.7°/s
}

}  // namespace
}  // namespace adcs::control::pointing
