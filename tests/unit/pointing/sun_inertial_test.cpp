// Sun-pointing and inertial-hold references.
#include <gtest/gtest.h>

#include "control/pointing/inertial_hold.hpp"
#include "control/pointing/sun_pointing.hpp"
#include "tests/unit/pointing/orbit_helpers.hpp"

namespace adcs::control::pointing {
namespace {

TEST(SunPointing, ChosenAxisPointsAtTheSunSecondaryAtOrbitNormal) {
  const math::Vec3f axes[] = {math::Vec3f::UnitX(), -math::Vec3f::UnitZ(),
                              math::Vec3f(1, 1, 0).normalized()};
  const math::Vec3f sec[] = {math::Vec3f::UnitY(), math::Vec3f::UnitX(), math::Vec3f::UnitZ()};
  NavInput n = testing::nav_of({math::Vec3d(7001, 0, 0), math::Vec3d(0, -1.04, 7.43)});
  n.sun_N = math::Vec3f(0.3F, 0.8F, -0.2F).normalized();
  n.sun_valid = true;
  const math::Vec3f h = n.r_N_km.cross(n.v_N_km_s).normalized();
  for (int k = 0; k < 3; ++k) {
    SunPointingReference s;
    ASSERT_EQ(s.configure(axes[k], sec[k]), Status::Ok);
    const StampedReference ref = s.evaluate(n);
    ASSERT_TRUE(ref.valid);
    // In B = R: the Sun has components a_B.
    EXPECT_LT((math::rotate(ref.value.q_RN, n.sun_N) - axes[k]).norm(), 1e-6F);
    // The secondary axis lies in the plane of ŝ and ĥ, on ĥ's side.
    const math::Vec3f h_R = math::rotate(ref.value.q_RN, h);
    EXPECT_NEAR(h_R.dot(axes[k].cross(sec[k]).normalized()), 0.0F, 1e-6F);
    EXPECT_GT(h_R.dot(sec[k]), 0.0F);
    EXPECT_EQ(ref.value.omega_RN_R.norm(), 0.0F);
  }
}

TEST(SunPointing, DegenerateAndInvalid) {
  SunPointingReference s;
  EXPECT_EQ(s.configure(math::Vec3f::UnitX(), math::Vec3f::UnitX()), Status::InvalidArgument);
  ASSERT_EQ(s.configure(math::Vec3f::UnitZ(), math::Vec3f::UnitX()), Status::Ok);
  NavInput n = testing::nav_of({math::Vec3d(7001, 0, 0), math::Vec3d(0, 7.5, 0)});
  n.sun_N = math::Vec3f::UnitZ();  // Sun along the orbit normal: β = 90°
  EXPECT_FALSE(s.evaluate(n).valid) << "sun_valid false";
  n.sun_valid = true;
  StampedReference ref = s.evaluate(n);
  ASSERT_TRUE(ref.valid);  // secondary switches to N x (N z is the Sun too)
  EXPECT_LT((math::rotate(ref.value.q_RN, n.sun_N) - math::Vec3f::UnitZ()).norm(), 1e-6F);
}

TEST(InertialHold, HoldsTheGivenAttitude) {
  const math::Quatf q = math::from_axis_angle(math::Vec3f(1, 2, 3).normalized(), 0.7F);
  const StampedReference ref = inertial_hold_reference(q, 123U);
  ASSERT_TRUE(ref.valid);
  EXPECT_EQ(ref.t_us, 123U);
  EXPECT_LT(math::angle_between(ref.value.q_RN, q), 1e-6F);
  EXPECT_EQ(ref.value.omega_RN_R.norm(), 0.0F);
  EXPECT_FALSE(inertial_hold_reference(math::Quatf(2, 0, 0, 0), 0).valid);
}

}  // namespace
}  // namespace adcs::control::pointing
