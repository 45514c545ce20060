// TRIAD (Shuster & Oh 1981): exact for noise-free vectors, primary matched exactly,
// degenerate and missing vectors flagged; agrees with Wahba/SVD on noise-free data.
#include <gtest/gtest.h>

#include "estimation/attitude/triad.hpp"
#include "estimation/attitude/wahba.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;
using adcs::est::PointSolution;
using adcs::est::VectorObservation;

VectorObservation<double> obs(const Quatd& q, const Vec3d& r) {
  VectorObservation<double> o;
  o.r_N = r;
  o.b_B = rotate(q, r);
  o.valid = true;
  return o;
}

TEST(Triad, KnownRotationAndAgreementWithWahba) {
  const Quatd q = from_euler123(Vec3d(0.3, -1.2, 2.5));
  const VectorObservation<double> a = obs(q, Vec3d(0.2, 0.9, -0.1)), b = obs(q, Vec3d(-0.7, 0.1, 0.4));
  const auto t = est::triad(a, b);
  ASSERT_TRUE(t.valid());
  EXPECT_LT(angle_between(t.q_BN, q), 1e-12);
  VectorObservation<double> o[2] = {a, b};
  EXPECT_LT(angle_between(t.q_BN, est::wahba_svd(o, 2).q_BN), 1e-10);
  // float
  VectorObservation<float> af, bf;
  af.b_B = a.b_B.cast<float>(); af.r_N = a.r_N.cast<float>(); af.valid = true;
  bf.b_B = b.b_B.cast<float>(); bf.r_N = b.r_N.cast<float>(); bf.valid = true;
  const auto tf = est::triad(af, bf);
  ASSERT_TRUE(tf.valid());
  EXPECT_LT(angle_between(tf.q_BN.cast<double>(), q), 1e-3);
}

TEST(Triad, PrimaryIsMatchedExactly) {
  const Quatd q = from_axis_angle(Vec3d(1, 1, 0).normalized(), 0.8);
  VectorObservation<double> a = obs(q, Vec3d(1, 0, 0)), b = obs(q, Vec3d(0, 1, 0));
  b.b_B = (b.b_B + Vec3d(0.05, -0.02, 0.03)).normalized();  // noisy secondary
  const auto t = est::triad(a, b);
  ASSERT_TRUE(t.valid());
  EXPECT_LT((rotate(t.q_BN, a.r_N) - a.b_B).norm(), 1e-12);
  EXPECT_GT(angle_between(t.q_BN, q), 1e-3);  // the secondary's error went into the attitude
}

TEST(Triad, ParallelAndMissingVectorsAreFlagged) {
  const Quatd q = Quatd::identity();
  VectorObservation<double> a = obs(q, Vec3d(1, 0, 0));
  VectorObservation<double> b = obs(q, Vec3d(1, deg2rad(2.0), 0));  // 2° < 5° minimum
  EXPECT_EQ(est::triad(a, b).status, PointSolution::Degenerate);
  b = obs(q, Vec3d(-1, 0, 0));
  EXPECT_EQ(est::triad(a, b).status, PointSolution::Degenerate);
  b = obs(q, Vec3d(0, 1, 0));
  b.valid = false;
  EXPECT_EQ(est::triad(a, b).status, PointSolution::TooFewVectors);
  b.valid = true;
  b.b_B = Vec3d(NAN, 1, 0);
  EXPECT_EQ(est::triad(a, b).status, PointSolution::Degenerate);
  EXPECT_FALSE(est::triad(a, b).valid());
}

}  // namespace
