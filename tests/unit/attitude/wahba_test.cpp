// Wahba / SVD method (seed 001 Eq. 5.1–5.7, 6.7–6.9): known rotations, the analytic
// covariance for orthogonal vectors, a Monte-Carlo check of Eq. 5.7, the trust test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "estimation/attitude/wahba.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;
using adcs::est::PointSolution;
using adcs::est::VectorObservation;

// Seed 001 §6.3.3: σ² = 0.0034 (sun), 0.0027 (magnetometer) in unit-vector coordinates.
constexpr double kASun = 1.0 / 0.0034;
constexpr double kAMag = 1.0 / 0.0027;

template <class T>
VectorObservation<T> obs(const Quat<T>& q_BN, const Vec3<T>& r_N, T a) {
  VectorObservation<T> o;
  o.r_N = r_N;
  o.b_B = rotate(q_BN, r_N);
  o.weight = a;
  o.valid = true;
  return o;
}

TEST(Wahba, PinnedConvention90degAboutZ) {
  // B = N turned +90° about z: x_N has components (0,-1,0) in B (common/math/quaternion.hpp).
  VectorObservation<double> o[2];
  o[0].r_N = {1, 0, 0}; o[0].b_B = {0, -1, 0}; o[0].valid = true; o[0].weight = kASun;
  o[1].r_N = {0, 0, 1}; o[1].b_B = {0, 0, 1}; o[1].valid = true; o[1].weight = kAMag;
  const auto s = est::wahba_svd(o, 2);
  ASSERT_TRUE(s.trusted());
  EXPECT_NEAR(s.q_BN.w, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.q_BN.z, std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(s.q_BN.x, 0.0, 1e-12);
  EXPECT_NEAR(s.q_BN.y, 0.0, 1e-12);
}

TEST(Wahba, RecoversKnownRotationsFloatAndDouble) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec3d ax = Vec3d(g(rng), g(rng), g(rng)).normalized();
    const Quatd q = from_axis_angle(ax, 3.0 * (k + 0.5) / 200.0);  // up to ~3 rad
    const Vec3d r1 = Vec3d(g(rng), g(rng), g(rng)).normalized();
    const Vec3d r2 = Vec3d(g(rng), g(rng), g(rng)).normalized();
    if (r1.cross(r2).norm() < 0.5) continue;  // ≥ 30°: trusted with the seed weights
    VectorObservation<double> od[2] = {obs(q, r1, kASun), obs(q, r2, kAMag)};
    const auto sd = est::wahba_svd(od, 2);
    ASSERT_TRUE(sd.trusted()) << sd.p_sum << " " << sd.p_max;
    EXPECT_LT(angle_between(sd.q_BN, q), 1e-10);
    EXPECT_NEAR(sd.loss, 0.0, 1e-8);  // Eq. 5.2: noise-free vectors fit exactly
    const Quatf qf = q.cast<float>();
    VectorObservation<float> of[2] = {obs(qf, Vec3f(r1.cast<float>()), float(kASun)),
                                      obs(qf, Vec3f(r2.cast<float>()), float(kAMag))};
    const auto sf = est::wahba_svd(of, 2, 0.1f);
    ASSERT_TRUE(sf.trusted());
    EXPECT_LT(angle_between(sf.q_BN, qf), 2e-3f);  // float: ~1e-3 rad incl. angle_between's own rounding
  }
}

TEST(Wahba, CovarianceOfOrthogonalVectorsIsAnalytic) {
  // b1 = x, b2 = y: P = (Σ a_i (I − b_i b_iᵀ))⁻¹ = diag(1/a2, 1/a1, 1/(a1+a2)) (Markley 1988).
  const Quatd q = Quatd::identity();
  VectorObservation<double> o[2] = {obs(q, Vec3d(1, 0, 0), kASun), obs(q, Vec3d(0, 1, 0), kAMag)};
  const auto s = est::wahba_svd(o, 2);
  ASSERT_TRUE(s.trusted());
  EXPECT_NEAR(s.P(0, 0), 1.0 / kAMag, 1e-12);
  EXPECT_NEAR(s.P(1, 1), 1.0 / kASun, 1e-12);
  EXPECT_NEAR(s.P(2, 2), 1.0 / (kASun + kAMag), 1e-12);
  EXPECT_NEAR(s.P(0, 1), 0.0, 1e-12);
  EXPECT_NEAR(s.p_sum, 0.0027 + 0.0034 + 1.0 / (kASun + kAMag), 1e-12);
  EXPECT_NEAR(s.p_max, 0.0034, 1e-12);
}

TEST(Wahba, CovarianceMatchesMonteCarlo) {
  // Vectors 60° apart, tangential Gaussian noise σ_i per axis (a_i = σ_i⁻²): the sample
  // covariance of the rotation-vector error (B axes) must match Eq. 5.7. 20000 samples give
  // ~1 % standard error on a variance; tolerance 5 %.
  const Quatd q = from_axis_angle(Vec3d(0.3, -0.5, 0.8).normalized(), 1.1);
  const Vec3d r1(1, 0, 0), r2(0.5, std::sqrt(0.75), 0);
  const double sg1 = 0.02, sg2 = 0.03;
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  Mat3d C = Mat3d::Zero();
  Mat3d P = Mat3d::Zero();
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    VectorObservation<double> o[2] = {obs(q, r1, 1.0 / (sg1 * sg1)), obs(q, r2, 1.0 / (sg2 * sg2))};
    for (int i = 0; i < 2; ++i) {
      const double sg = i == 0 ? sg1 : sg2;
      Vec3d v(g(rng), g(rng), g(rng));
      v -= o[i].b_B * o[i].b_B.dot(v);  // tangential
      o[i].b_B = (o[i].b_B + sg * v).normalized();
    }
    const auto s = est::wahba_svd(o, 2);
    ASSERT_TRUE(s.trusted());
    const Vec3d e = to_rotation_vector(attitude_error(s.q_BN, q));
    C += e * e.transpose() / n;
    P = s.P;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(C(i, j), P(i, j), 0.05 * P.diagonal().maxCoeff()) << i << "," << j;
    }
    EXPECT_NEAR(C(i, i) / P(i, i), 1.0, 0.05) << i;
  }
}

TEST(Wahba, NearParallelIsNotTrustedAndReported) {
  const Quatd q = from_axis_angle(Vec3d(0, 0, 1), 0.4);
  const Vec3d r1(1, 0, 0);
  for (double ang_deg : {0.5, 2.0}) {
    const double a = deg2rad(ang_deg);
    VectorObservation<double> o[2] = {obs(q, r1, kASun),
                                      obs(q, Vec3d(std::cos(a), std::sin(a), 0), kAMag)};
    const auto s = est::wahba_svd(o, 2);
    EXPECT_EQ(s.status, PointSolution::NotTrusted) << ang_deg;
    EXPECT_GT(s.p_sum, 0.1) << ang_deg;
    EXPECT_LT(angle_between(s.q_BN, q), 1e-6);  // computed attitude still reported, not identity
  }
  // 30° apart with the seed weights: trusted (p_max = 1/(s2+s3) ≈ 0.024 rad²).
  const double a = deg2rad(30.0);
  VectorObservation<double> o[2] = {obs(q, r1, kASun), obs(q, Vec3d(std::cos(a), std::sin(a), 0), kAMag)};
  const auto s = est::wahba_svd(o, 2);
  EXPECT_TRUE(s.trusted());
  EXPECT_LT(s.p_max, 0.1);
  // Exactly parallel in float: degenerate or untrusted, never trusted.
  VectorObservation<float> of[2];
  of[0].b_B = of[1].b_B = of[0].r_N = of[1].r_N = Vec3f(0.6f, 0.8f, 0.0f);
  of[0].valid = of[1].valid = true;
  EXPECT_FALSE(est::wahba_svd(of, 2, 0.1f).trusted());
}

TEST(Wahba, SeedSumOfElementsMissesAxisOrthogonalToOnes) {
  // Near-parallel vectors about d = (1,−1,0)/√2: the unobservable axis is d, and 1ᵀP1
  // (the seed's metric) stays small while the largest eigenvalue is huge. Not trusted.
  const Vec3d d = Vec3d(1, -1, 0).normalized();
  const Vec3d p = Vec3d(0, 0, 1);
  const double e = deg2rad(0.5);
  const Quatd q = Quatd::identity();
  VectorObservation<double> o[2] = {obs(q, Vec3d(d + e * p).normalized(), kASun),
                                    obs(q, Vec3d(d - e * p).normalized(), kAMag)};
  const auto s = est::wahba_svd(o, 2);
  EXPECT_LT(s.p_sum, 0.1);
  EXPECT_GT(s.p_max, 1.0);
  EXPECT_EQ(s.status, PointSolution::NotTrusted);
}

TEST(Wahba, EclipseOneVectorIsNotSolvable) {
  const Quatd q = from_axis_angle(Vec3d(1, 0, 0), 0.3);
  VectorObservation<double> o[2] = {obs(q, Vec3d(1, 0, 0), kASun), obs(q, Vec3d(0, 1, 0), kAMag)};
  o[0].valid = false;  // eclipse: no sun vector
  const auto s = est::wahba_svd(o, 2);
  EXPECT_EQ(s.status, PointSolution::TooFewVectors);
  EXPECT_FALSE(s.trusted());
  EXPECT_EQ(s.n_used, 1);
  // A NaN or zero vector counts as missing too.
  o[0].valid = true;
  o[0].b_B = Vec3d(NAN, 0, 0);
  EXPECT_EQ(est::wahba_svd(o, 2).status, PointSolution::TooFewVectors);
  o[0].b_B = Vec3d::Zero();
  EXPECT_EQ(est::wahba_svd(o, 2).status, PointSolution::TooFewVectors);
  EXPECT_EQ(est::wahba_svd<double>(nullptr, 2).status, PointSolution::TooFewVectors);
}

TEST(Wahba, ThreeVectorsReduceTheCovariance) {
  const Quatd q = from_axis_angle(Vec3d(0, 1, 0), -0.9);
  VectorObservation<double> o[3] = {obs(q, Vec3d(1, 0, 0), kASun), obs(q, Vec3d(0, 1, 0), kAMag),
                                    obs(q, Vec3d(0, 0, 1), kAMag)};
  const auto s2 = est::wahba_svd(o, 2);
  const auto s3 = est::wahba_svd(o, 3);
  ASSERT_TRUE(s3.trusted());
  EXPECT_LT(angle_between(s3.q_BN, q), 1e-10);
  EXPECT_LT(s3.P.trace(), s2.P.trace());
  EXPECT_EQ(s3.n_used, 3);
}

}  // namespace
