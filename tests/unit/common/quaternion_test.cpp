// Pins the project's quaternion convention (docs/CONVENTIONS.md) with hand-checked numbers.
#include "common/math/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace adcs::math;

namespace {

constexpr double kTol = 1e-12;

Quatd random_quat(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return normalized(Quatd(n(rng), n(rng), n(rng), n(rng)));
}

void expect_vec_near(const Vec3d& a, const Vec3d& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

void expect_same_attitude(const Quatd& a, const Quatd& b, double tol) {
  const Quatd na = normalized(a), nb = normalized(b);
  EXPECT_NEAR(na.w, nb.w, tol);
  EXPECT_NEAR(na.x, nb.x, tol);
  EXPECT_NEAR(na.y, nb.y, tol);
  EXPECT_NEAR(na.z, nb.z, tol);
}

}  // namespace

// CONVENTIONS.md: B is N turned +90° about z → q_BN = (cos45°, 0, 0, sin45°), x_B = y_N,
// and x_N has components (0, −1, 0) in B.
TEST(QuaternionConvention, Plus90AboutZ) {
  const Quatd q_BN = from_axis_angle<double>(Vec3d::UnitZ(), deg2rad(90.0));
  EXPECT_NEAR(q_BN.w, std::cos(deg2rad(45.0)), kTol);
  EXPECT_NEAR(q_BN.x, 0.0, kTol);
  EXPECT_NEAR(q_BN.y, 0.0, kTol);
  EXPECT_NEAR(q_BN.z, std::sin(deg2rad(45.0)), kTol);

  const Vec3d xN_in_B = rotate(q_BN, Vec3d::UnitX());
  expect_vec_near(xN_in_B, Vec3d(0, -1, 0), kTol);
  const Mat3d dcm_BN = to_dcm(q_BN);
  expect_vec_near(dcm_BN * Vec3d::UnitX(), Vec3d(0, -1, 0), kTol);
  // x_B expressed in N is the first row of dcm_BN: it is y_N.
  expect_vec_near(dcm_BN.row(0).transpose(), Vec3d::UnitY(), kTol);
}

TEST(QuaternionConvention, HamiltonUnitProducts) {
  const Quatd i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  expect_same_attitude(hamilton(i, j), k, kTol);  // ij = k (Hamilton, not JPL)
  const Quatd ji = hamilton(j, i);
  EXPECT_NEAR(ji.z, -1.0, kTol);
}

TEST(QuaternionConvention, ComposeMirrorsDcmProduct) {
  std::mt19937 rng(1);
  for (int n = 0; n < 100; ++n) {
    const Quatd q_CB = random_quat(rng), q_BN = random_quat(rng);
    const Mat3d expected = to_dcm(q_CB) * to_dcm(q_BN);
    const Mat3d got = to_dcm(compose(q_CB, q_BN));
    EXPECT_LT((expected - got).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(QuaternionConvention, RotateMatchesDcmAndSandwich) {
  std::mt19937 rng(2);
  for (int n = 0; n < 100; ++n) {
    const Quatd q = random_quat(rng);
    const Vec3d v(0.3, -1.2, 2.5);
    const Vec3d by_dcm = to_dcm(q) * v;
    // seed 001 Eq. (A.13): frame rotation w = q* ⊗ v ⊗ q
    const Quatd w = hamilton(hamilton(conjugate(q), Quatd(0.0, v)), q);
    expect_vec_near(rotate(q, v), by_dcm, 1e-12);
    expect_vec_near(w.vec(), by_dcm, 1e-12);
  }
}

TEST(QuaternionConvention, DcmRoundTripAllBranches) {
  std::mt19937 rng(3);
  // Include rotations of ~180° about each axis, which exercise the non-trace pivots.
  const Quatd special[] = {Quatd(0, 1, 0, 0), Quatd(0, 0, 1, 0), Quatd(0, 0, 0, 1),
                           normalized(Quatd(1e-3, 1, 1e-3, 0)), Quatd()};
  for (const auto& q : special) {
    expect_same_attitude(from_dcm(to_dcm(q)), q, 1e-12);
  }
  for (int n = 0; n < 200; ++n) {
    const Quatd q = random_quat(rng);
    expect_same_attitude(from_dcm(to_dcm(q)), q, 1e-12);
    const Mat3d c = to_dcm(q);
    EXPECT_LT((c * c.transpose() - Mat3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(c.determinant(), 1.0, 1e-12);
  }
}

// Euler 1-2-3: dcm_BN = R3(ψ) R2(θ) R1(φ) with passive elementary rotations.
TEST(Euler123, MatchesElementaryRotationsAndRoundTrips) {
  auto R1 = [](double a) { Mat3d m; m << 1, 0, 0, 0, std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a); return m; };
  auto R2 = [](double a) { Mat3d m; m << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a); return m; };
  auto R3 = [](double a) { Mat3d m; m << std::cos(a), std::sin(a), 0, -std::sin(a), std::cos(a), 0, 0, 0, 1; return m; };
  const Vec3d e(deg2rad(10.0), deg2rad(-20.0), deg2rad(30.0));
  const Quatd q = from_euler123(e);
  const Mat3d expected = R3(e.z()) * R2(e.y()) * R1(e.x());
  EXPECT_LT((to_dcm(q) - expected).cwiseAbs().maxCoeff(), 1e-12);
  expect_vec_near(to_euler123(q), e, 1e-12);
  // Pure roll of +90°: y_B = z_N.
  const Quatd roll = from_euler123(Vec3d(deg2rad(90.0), 0, 0));
  expect_vec_near(to_dcm(roll).row(1).transpose(), Vec3d::UnitZ(), 1e-12);
}

TEST(SmallAngleError, IsRotationVectorToFirstOrder) {
  const Quatd q_RN = from_euler123(Vec3d(0.1, 0.2, 0.3));
  const Vec3d delta(1e-3, -2e-3, 0.5e-3);  // small rotation of B from R, in R(≈B)
  const Quatd q_BN = compose(from_rotation_vector(delta), q_RN);
  const Quatd q_BR = attitude_error(q_BN, q_RN);
  expect_vec_near(small_angle_error(q_BR), delta, 1e-9);
  expect_vec_near(to_rotation_vector(q_BR), delta, 1e-14);
  expect_same_attitude(from_small_angle_error(small_angle_error(q_BR)), q_BR, 1e-14);
  EXPECT_NEAR(angle_between(q_BN, q_RN), delta.norm(), 1e-14);
}

TEST(SmallAngleError, SignOfDoubleCoverIsRemoved) {
  const Quatd q(-0.9, 0.1, 0.2, std::sqrt(1 - 0.81 - 0.01 - 0.04));
  const Vec3d a = small_angle_error(q);
  EXPECT_NEAR(a.x(), -0.2, 1e-12);  // w made positive first
}

TEST(Kinematics, DerivativeMatchesExactPropagation) {
  const Quatd q0 = from_euler123(Vec3d(0.3, -0.4, 1.0));
  const Vec3d w(0.1, -0.2, 0.3);  // omega_BN_B [rad/s]
  const double dt = 1e-6;
  const Quatd q1 = propagate(q0, w, dt);
  const Quatd d = derivative(q0, w);
  EXPECT_NEAR((q1.w - q0.w) / dt, d.w, 1e-6);
  EXPECT_NEAR((q1.x - q0.x) / dt, d.x, 1e-6);
  EXPECT_NEAR((q1.y - q0.y) / dt, d.y, 1e-6);
  EXPECT_NEAR((q1.z - q0.z) / dt, d.z, 1e-6);
  // Spinning about z_B at 90°/s for 1 s turns B by +90° about z: x_N appears at (0,-1,0).
  const Quatd q = propagate(Quatd(), Vec3d(0, 0, deg2rad(90.0)), 1.0);
  expect_vec_near(rotate(q, Vec3d::UnitX()), Vec3d(0, -1, 0), 1e-12);
}

TEST(Quaternion, NormalizedHandlesDegenerateInput) {
  expect_same_attitude(normalized(Quatd(0, 0, 0, 0)), Quatd(), 0.0);
  expect_same_attitude(normalized(Quatd(NAN, 0, 0, 0)), Quatd(), 0.0);
}

TEST(Quaternion, FloatInstantiationAgreesWithDouble) {
  const Quatd qd = from_euler123(Vec3d(0.5, 0.25, -1.0));
  const Quatf qf = qd.cast<float>();
  const Vec3f vf = rotate(qf, Vec3f(1.0F, 2.0F, 3.0F));
  const Vec3d vd = rotate(qd, Vec3d(1.0, 2.0, 3.0));
  EXPECT_NEAR(vf.x(), vd.x(), 1e-5);
  EXPECT_NEAR(vf.y(), vd.y(), 1e-5);
  EXPECT_NEAR(vf.z(), vd.z(), 1e-5);
}
