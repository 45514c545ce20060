// Rigid-body dynamics and the RKMK4 integrator against seed 001 App. C and analytic solutions.
#include <gtest/gtest.h>

#include "host_sim/truth/rigid_body.hpp"

namespace adcs::sim {
namespace {

using math::Mat3d;
using math::Quatd;
using math::Vec3d;

TEST(RigidBody, KinematicsEqualsSeedEqC10C11) {
  // Seed 001 Eq. (C.11): q̇ = ½ Ω(ω) q with q = (q1 q2 q3 q4), scalar last, Ω from Eq. (C.10).
  const Vec3d w(0.3, -0.7, 1.1);
  const Quatd q = math::normalized(Quatd(0.4, -0.2, 0.7, 0.5));
  Eigen::Matrix4d omega;
  omega << 0, w.z(), -w.y(), w.x(),
           -w.z(), 0, w.x(), w.y(),
           w.y(), -w.x(), 0, w.z(),
           -w.x(), -w.y(), -w.z(), 0;
  const Eigen::Vector4d q_seed(q.x, q.y, q.z, q.w);
  const Eigen::Vector4d qdot_seed = 0.5 * omega * q_seed;
  const Quatd qdot = math::derivative(q, w);  // ½ q ⊗ (0, ω), the project convention
  EXPECT_NEAR(qdot.x, qdot_seed[0], 1e-15);
  EXPECT_NEAR(qdot.y, qdot_seed[1], 1e-15);
  EXPECT_NEAR(qdot.z, qdot_seed[2], 1e-15);
  EXPECT_NEAR(qdot.w, qdot_seed[3], 1e-15);
}

TEST(RigidBody, AngularAccelerationSatisfiesEulerEqC18) {
  // J ω̇ = −ω × (J ω) + τ, seed 001 Eq. (C.18), for a full (non-diagonal) inertia.
  Mat3d J;
  J << 0.0022, 1e-5, -2e-5, 1e-5, 0.0021, 3e-5, -2e-5, 3e-5, 0.0017;
  const Inertia in(J);
  const Vec3d w(0.2, -0.1, 0.4), tau(1e-7, -3e-7, 2e-7);
  const Vec3d a = angular_acceleration(in, w, tau);
  EXPECT_NEAR((J * a + w.cross(J * w) - tau).norm(), 0.0, 1e-20);
  // Hand value for a principal body: ω̇x = (Iy − Iz)/Ix ωy ωz = (2 − 3)/1 · 1 · 2 = −2 rad/s².
  const Inertia diag(Vec3d(1.0, 2.0, 3.0).asDiagonal());
  EXPECT_NEAR(angular_acceleration(diag, Vec3d(0.0, 1.0, 2.0), Vec3d::Zero()).x(), -2.0, 1e-15);
}

TEST(RigidBody, ConstantRateAboutPrincipalAxisIsExact) {
  // Spin about a principal axis: ω constant, q(t) = (cos ωt/2, sin ωt/2 · e). 720 deg/s for 10 s.
  const Mat3d J = Vec3d(0.0017, 0.0022, 0.0022).asDiagonal();
  const double w = math::deg2rad(720.0);
  RigidBodyState s;
  s.omega_BN_B = Vec3d(0.0, 0.0, w);
  for (int k = 0; k < 100; ++k) step(s, J, Vec3d::Zero(), 0.1);
  const Quatd expected = math::from_axis_angle<double>(Vec3d::UnitZ(), w * 10.0);
  EXPECT_NEAR(math::angle_between(s.q_BN, expected), 0.0, 1e-9);
  EXPECT_NEAR((s.omega_BN_B - Vec3d(0, 0, w)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(s.q_BN.norm(), 1.0, 1e-15);
}

TEST(RigidBody, ConstantTorqueFromRestFollowsUniformAcceleration) {
  // τ about principal x from rest: ω = τ/I t, angle = ½ τ/I t² (zero-order hold). RK4 is exact
  // for this polynomial motion; after 20 s: ω = 1e-6/0.0017·20 = 0.011765 rad/s, angle 0.117647 rad.
  const Mat3d J = Vec3d(0.0017, 0.0022, 0.0022).asDiagonal();
  RigidBodyState s;
  for (int k = 0; k < 200; ++k) step(s, J, Vec3d(1e-6, 0.0, 0.0), 0.1);
  EXPECT_NEAR(s.omega_BN_B.x(), 0.0117647058823529, 1e-15);
  const Vec3d rv = math::to_rotation_vector(s.q_BN);
  EXPECT_NEAR(rv.x(), 0.1176470588235294, 1e-12);
  EXPECT_NEAR(rv.tail<2>().norm(), 0.0, 1e-15);
}

TEST(RigidBody, AxisymmetricTorqueFreePrecessionMatchesAnalytic) {
  // J = diag(It, It, Ia): body-frame ω⊥ turns at λ = (It − Ia)/It · ωa:
  // ωx = ω⊥ cos λt, ωy = −ω⊥ sin λt, ωz = ωa (Euler equations, seed Eq. C.18).
  const double it = 0.0022, ia = 0.0017, wp = 0.5, wa = 3.0;
  const Mat3d J = Vec3d(it, it, ia).asDiagonal();
  const double lambda = (it - ia) / it * wa;
  RigidBodyState s;
  s.omega_BN_B = Vec3d(wp, 0.0, wa);
  const double t = 100.0;
  for (int k = 0; k < 1000; ++k) step(s, J, Vec3d::Zero(), 0.1);
  // RK4 phase error ≈ N (hλ)^5/120 with h = 0.025 s (4 sub-steps), λ = 0.68 rad/s, N = 4000:
  // 5e-8 rad, i.e. 2.4e-8 rad/s on ω⊥ = 0.5 rad/s.
  EXPECT_NEAR(s.omega_BN_B.x(), wp * std::cos(lambda * t), 1e-7);
  EXPECT_NEAR(s.omega_BN_B.y(), -wp * std::sin(lambda * t), 1e-7);
  EXPECT_NEAR(s.omega_BN_B.z(), wa, 1e-15);
}

TEST(RigidBody, SubstepsScaleWithRate) {
  const Inertia in(Vec3d(0.0017, 0.0022, 0.0022).asDiagonal().toDenseMatrix());
  const IntegratorSettings st;  // 0.1 rad per sub-step
  RigidBodyState s;
  EXPECT_EQ(substep_count(in, s, Vec3d::Zero(), 0.1, st), 1);
  s.omega_BN_B = Vec3d(math::deg2rad(720.0), 0.0, 0.0);  // 1.2566 rad per 0.1 s → 13
  EXPECT_EQ(substep_count(in, s, Vec3d::Zero(), 0.1, st), 13);
  s.omega_BN_B = Vec3d(1e6, 0.0, 0.0);
  EXPECT_EQ(substep_count(in, s, Vec3d::Zero(), 0.1, st), st.max_substeps);
}

TEST(RigidBody, SubsteppingIsWhatKeepsFastSpinsAccurate) {
  // With one sub-step per 0.1 s at 720 deg/s the energy error is far above the default's.
  const Mat3d J = (Mat3d() << 0.0022, 1e-5, -2e-5, 1e-5, 0.0021, 3e-5, -2e-5, 3e-5, 0.0017).finished();
  const Vec3d w0 = Vec3d(1.0, -2.0, 3.0).normalized() * math::deg2rad(720.0);
  IntegratorSettings coarse;
  coarse.max_angle_per_substep = 100.0;
  auto energy_error = [&](const IntegratorSettings& st) {
    RigidBodyState s;
    s.omega_BN_B = w0;
    const double e0 = rotational_energy(J, s);
    for (int k = 0; k < 1000; ++k) step(s, J, Vec3d::Zero(), 0.1, st);
    return std::abs(rotational_energy(J, s) - e0) / e0;
  };
  const double fine = energy_error(IntegratorSettings{});
  const double rough = energy_error(coarse);
  EXPECT_LT(fine, 1e-8);  // measured 1.5e-9 over these 100 s
  EXPECT_GT(rough, 100.0 * fine) << "fine " << fine << " rough " << rough;
}

}  // namespace
}  // namespace adcs::sim
