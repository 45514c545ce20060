// Nadir / orbit-frame reference: axes of seed 001 §2.2.3 (z = −r̂, y = −ĥ), equality with
// estimation/frames q_ON, two-body rate (0, −|h|/r², 0), and finite differences of the
// attitude and of the rate on an eccentric orbit.
#include <gtest/gtest.h>

#include "control/pointing/nadir.hpp"
#include "estimation/frames/orbit_frame.hpp"
#include "tests/unit/pointing/orbit_helpers.hpp"

namespace adcs::control::pointing {
namespace {

using testing::State;

State eccentric_state() {  // a = 7001 km, e = 0.05, i = 98°, at 40° true anomaly
  const double a = 7001.0, e = 0.05, nu = 40.0 * M_PI / 180, inc = 98.0 * M_PI / 180;
  const double p = a * (1 - e * e), r = p / (1 + e * std::cos(nu)), mu = 398600.4418;
  const math::Vec3d r_pf(r * std::cos(nu), r * std::sin(nu), 0);
  const math::Vec3d v_pf(-std::sqrt(mu / p) * std::sin(nu), std::sqrt(mu / p) * (e + std::cos(nu)), 0);
  const math::Mat3d rx = Eigen::AngleAxisd(inc, math::Vec3d::UnitX()).toRotationMatrix();
  return State{rx * r_pf, rx * v_pf};
}

TEST(Nadir, AxesAreTheSeedOrbitFrame) {
  const State s = eccentric_state();
  const StampedReference ref = nadir_reference(testing::nav_of(s));
  ASSERT_TRUE(ref.valid);
  const math::Vec3d r_hat = s.r.normalized(), h_hat = s.r.cross(s.v).normalized();
  const math::Vec3d z_R = math::rotate(ref.value.q_RN.cast<double>(), r_hat);
  const math::Vec3d y_R = math::rotate(ref.value.q_RN.cast<double>(), h_hat);
  EXPECT_NEAR(z_R.z(), -1.0, 1e-6);  // −r̂ is +z_R
  EXPECT_NEAR(y_R.y(), -1.0, 1e-6);  // −ĥ is +y_R
  const math::Quatd q_on = est::q_ON(s.r, s.v).value();
  EXPECT_LT(math::angle_between(ref.value.q_RN.cast<double>(), q_on), 2e-6);
}

TEST(Nadir, RateMatchesTwoBodyAndFiniteDifference) {
  const State s0 = eccentric_state();
  const StampedReference ref = nadir_reference(testing::nav_of(s0));
  ASSERT_TRUE(ref.valid);
  const double h_mag = s0.r.cross(s0.v).norm(), r2 = s0.r.squaredNorm();
  EXPECT_NEAR(ref.value.omega_RN_R.y(), -h_mag / r2, 1e-9);
  const double dt = 2.0;
  const StampedReference rp = nadir_reference(testing::nav_of(testing::propagate(s0, dt)));
  const StampedReference rm = nadir_reference(testing::nav_of(testing::propagate(s0, -dt)));
  const math::Vec3d w_fd = testing::fd_rate(rm.value.q_RN, rp.value.q_RN, dt);
  EXPECT_LT((w_fd - ref.value.omega_RN_R.cast<double>()).norm(), 5e-7) << w_fd.transpose();
  // ω̇ against the difference of the rates 20 s apart (nonzero: r·v ≠ 0 on this orbit).
  const double dt2 = 10.0;
  const StampedReference a = nadir_reference(testing::nav_of(testing::propagate(s0, dt2)));
  const StampedReference b = nadir_reference(testing::nav_of(testing::propagate(s0, -dt2)));
  const double wdot_fd = (a.value.omega_RN_R.y() - b.value.omega_RN_R.y()) / (2 * dt2);
  EXPECT_GT(std::abs(ref.value.omega_dot_RN_R.y()), 1e-8);
  EXPECT_NEAR(ref.value.omega_dot_RN_R.y(), wdot_fd, 0.01 * std::abs(wdot_fd));
}

TEST(Nadir, InvalidInputs) {
  NavInput n = testing::nav_of(eccentric_state());
  n.valid = false;
  EXPECT_FALSE(nadir_reference(n).valid);
  n = testing::nav_of(State{math::Vec3d(7000, 0, 0), math::Vec3d(7, 0, 0)});  // r ∥ v
  EXPECT_FALSE(nadir_reference(n).valid);
  n = testing::nav_of(State{math::Vec3d::Zero(), math::Vec3d(0, 7, 0)});
  EXPECT_FALSE(nadir_reference(n).valid);
}

}  // namespace
}  // namespace adcs::control::pointing
