#include <gtest/gtest.h>

#include <cmath>

#include "common/math/quaternion.hpp"
#include "estimation/frames/ned.hpp"
#include "estimation/frames/orbit_frame.hpp"

namespace adcs::est {
namespace {

constexpr double kDeg = math::kPi<double> / 180.0;

TEST(OrbitFrame, CircularEquatorialHandCase) {
  // r along x_N, v along y_N (prograde equatorial): z_O = -x_N (nadir), x_O = y_N (velocity),
  // y_O = -z_N (minus the orbit normal).
  const auto m = dcm_ON<double>(math::Vec3d(7000e3, 0, 0), math::Vec3d(0, 7.5e3, 0));
  ASSERT_TRUE(m.ok());
  math::Mat3d ref;
  ref << 0, 1, 0, 0, 0, -1, -1, 0, 0;
  EXPECT_LT((m.value() - ref).norm(), 1e-15);
  EXPECT_NEAR(m.value().determinant(), 1.0, 1e-15);
  // Nadir seen in O is +z.
  EXPECT_LT((m.value() * math::Vec3d(-1, 0, 0) - math::Vec3d::UnitZ()).norm(), 1e-15);
}

TEST(OrbitFrame, EllipticInclinedIsOrthonormalAndQuaternionMatches) {
  const math::Vec3d r(-2000e3, 6000e3, 2500e3), v(-6.2e3, -1.5e3, 3.9e3);
  const auto m = dcm_ON(r, v);
  const auto q = q_ON(r, v);
  ASSERT_TRUE(m.ok() && q.ok());
  EXPECT_LT((m.value() * m.value().transpose() - math::Mat3d::Identity()).norm(), 1e-14);
  EXPECT_NEAR(m.value().determinant(), 1.0, 1e-14);
  EXPECT_LT((math::to_dcm(q.value()) - m.value()).norm(), 1e-14);
  const math::Vec3d v_O = m.value() * v;
  EXPECT_NEAR(v_O.y(), 0.0, 1e-9);   // velocity lies in the x-z plane of O
  EXPECT_GT(v_O.x(), 0.0);           // and forward
  EXPECT_NEAR((m.value() * r).normalized().z(), -1.0, 1e-15);
}

TEST(OrbitFrame, DegenerateInputsRejected) {
  EXPECT_EQ(dcm_ON<double>(math::Vec3d(7e6, 0, 0), math::Vec3d(1e3, 0, 0)).status(), Status::InvalidArgument);
  EXPECT_EQ(dcm_ON<double>(math::Vec3d::Zero(), math::Vec3d(0, 1e3, 0)).status(), Status::InvalidArgument);
  EXPECT_EQ(q_ON<float>(math::Vec3f(7e6f, 0, 0), math::Vec3f::Zero()).status(), Status::InvalidArgument);
}

TEST(Ned, HandCases) {
  // At (0, 0): north = z_E, east = y_E, down = -x_E.
  math::Mat3d ref;
  ref << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  EXPECT_LT((dcm_EL<double>(0.0, 0.0) - ref).norm(), 1e-15);
  // At the north pole with lon 0: north = -x_E, east = y_E, down = -z_E.
  ref << -1, 0, 0, 0, 1, 0, 0, 0, -1;
  EXPECT_LT((dcm_EL<double>(90.0 * kDeg, 0.0) - ref).norm(), 1e-15);
  // At (45 N, 90 E): east = -x_E.
  EXPECT_LT((dcm_EL<double>(45.0 * kDeg, 90.0 * kDeg).col(1) - math::Vec3d(-1, 0, 0)).norm(), 1e-15);
  const math::Mat3d m = dcm_EL<double>(0.3, -1.2);
  EXPECT_LT((m * dcm_LE<double>(0.3, -1.2) - math::Mat3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(m.determinant(), 1.0, 1e-15);
}

}  // namespace
}  // namespace adcs::est
