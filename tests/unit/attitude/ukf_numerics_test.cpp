// UKF numerics: the unscented transform of the error state against the linear covariance
// propagation, the gyro-only update against the scalar Kalman formula, NaN/missing inputs,
// Cholesky-failure recovery, bias memory across off/on, CRF rotation, initialisation, the
// a-priori attitude free of the step's gyro sample.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "estimation/attitude/attitude_ukf.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;
using est::UkfConfig;
using est::UkfInput;

template <class F>
F make(const UkfConfig<typename F::VecL::Scalar>& c = {}) {
  F f;
  EXPECT_EQ(f.configure(c), Status::Ok);
  return f;
}

TEST(UkfNumerics, PredictMatchesLinearCovariancePropagation) {
  // ω = 0, no torque, dt = 1 s, no measurement: δq ≈ ½ δω dt (half-angle error state), so
  // with the seed's order (Q after step 1.8): P_qq' = P_qq + ¼ dt² P_ωω + Q_q,
  // P_qω' = ½ dt P_ωω, P_ωω' = P_ωω + Q_ω (seed P0, Q); with Q before the sigma points
  // (default) the same with P_ωω + Q_ω, P_qq + Q_q inside: P_qq' = 1e-3 + 1e-6 + ¼·1.01e-3.
  UkfConfig<double> seed_order;
  seed_order.process_noise_before_sigma = false;
  auto f = make<est::AttitudeUkf6d>(seed_order);
  ASSERT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0), Status::Ok);
  UkfInput<double> in;
  in.t_us = 1000000;
  in.dt_s = 1.0;
  ASSERT_EQ(f.step(in), Status::Ok);
  const auto& P = f.covariance();
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(P(i, i), 1e-3 + 0.25e-3 + 1e-6, 1e-3 * 1.251e-3) << i;
    EXPECT_NEAR(P(i, i + 3), 0.5e-3, 1e-2 * 0.5e-3) << i;
    EXPECT_NEAR(P(i + 3, i + 3), 1e-3 + 1e-5, 1e-9) << i;
  }
  auto g = make<est::AttitudeUkf6d>();
  ASSERT_EQ(g.init(Quatd::identity(), Vec3d::Zero(), 0), Status::Ok);
  ASSERT_EQ(g.step(in), Status::Ok);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(g.covariance()(i, i), 1.001e-3 + 0.25 * 1.01e-3, 1e-3 * 1.2535e-3) << i;
    EXPECT_NEAR(g.covariance()(i, i + 3), 0.505e-3, 1e-2 * 0.505e-3) << i;
    EXPECT_NEAR(g.covariance()(i + 3, i + 3), 1e-3 + 1e-5, 1e-9) << i;
  }
  EXPECT_EQ(f.output().value.blocks, 0);
  EXPECT_TRUE(f.output().valid);
  EXPECT_EQ(f.output().t_us, 1000000u);
}

TEST(UkfNumerics, RateProcessNoiseCanBeReplaced) {
  // As above (ω = 0, no measurement, dt = 1 s): P_ωω' = P_ωω + Q_ω, now with the replaced
  // Q_ω = 3e-4 instead of the configured 1e-5; the attitude and bias states keep theirs.
  auto f = make<est::AttitudeUkf6d>();
  EXPECT_EQ(f.set_rate_process_noise(3e-4), Status::Ok);
  ASSERT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0), Status::Ok);
  UkfInput<double> in;
  in.t_us = 1000000;
  in.dt_s = 1.0;
  ASSERT_EQ(f.step(in), Status::Ok);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(f.covariance()(i + 3, i + 3), 1e-3 + 3e-4, 1e-9) << i;
  EXPECT_NEAR(f.covariance()(0, 0), 1.001e-3 + 0.25 * 1.3e-3, 1e-3 * 1.33e-3);
  // Refused, and nothing changed: negative, NaN, before configure, with gyro propagation.
  EXPECT_EQ(f.set_rate_process_noise(-1e-9), Status::InvalidArgument);
  EXPECT_EQ(f.set_rate_process_noise(std::numeric_limits<double>::quiet_NaN()), Status::InvalidArgument);
  est::AttitudeUkf6d unconfigured;
  EXPECT_EQ(unconfigured.set_rate_process_noise(1e-9), Status::InvalidArgument);
  UkfConfig<double> gp;
  gp.gyro_propagation = true;
  auto g = make<est::AttitudeUkf6d>(gp);
  EXPECT_EQ(g.set_rate_process_noise(1e-9), Status::InvalidArgument);
  in.t_us = 2000000;
  const double p_before = f.covariance()(3, 3);
  ASSERT_EQ(f.step(in), Status::Ok);
  EXPECT_NEAR(f.covariance()(3, 3), p_before + 3e-4, 1e-9);
}

TEST(UkfNumerics, GyroOnlyUpdateIsTheScalarKalmanUpdate) {
  // Rate block only: ẑ = ω, so P_ωω+ = P R / (P + R) and ω+ = ω + P/(P+R) (z − ω).
  auto f = make<est::AttitudeUkf6d>();
  ASSERT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0), Status::Ok);
  UkfInput<double> in;
  in.dt_s = 1.0;
  in.gyro_fresh = true;
  in.omega_meas_B = Vec3d(0.01, -0.02, 0.005);
  ASSERT_EQ(f.step(in), Status::Ok);
  // (With the seed's literal order the innovation variance would be 1e-3 + r: Q missing.)
  const double p = 1e-3 + 1e-5, r = 1.2e-5, k = p / (p + r);
  EXPECT_EQ(f.output().value.blocks, est::kBlockGyro);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(f.covariance()(i + 3, i + 3), p * r / (p + r), 1e-3 * p * r / (p + r));
    EXPECT_NEAR(f.output().value.omega_BN_B(i), k * in.omega_meas_B(i), 1e-9);
    EXPECT_NEAR(f.output().value.innovation_var(6 + i), p + r, 1e-9);
  }
}

TEST(UkfNumerics, WeightsFromAlphaBetaKappa) {
  // α = 1, β = 0, κ = 0 (λ = 0): W0 = 0, the sigma points sit at ±√L σ; the predicted P of a
  // no-measurement step must be the same as with the seed's α = √3 (linear case).
  UkfConfig<double> c;
  c.alpha = 1.0;
  c.beta = 0.0;
  auto f = make<est::AttitudeUkf12d>(c);
  ASSERT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0), Status::Ok);
  UkfInput<double> in;
  in.dt_s = 1.0;
  ASSERT_EQ(f.step(in), Status::Ok);
  EXPECT_NEAR(f.covariance()(3, 3), 1e-3 + 1e-5, 1e-9);
  EXPECT_NEAR(f.covariance()(0, 0), 1.2535e-3, 2e-6);
  c.alpha = -1.0;  // λ + L = L > 0 still; κ = −L makes L + λ = 0: rejected
  c.kappa = -12.0;
  est::AttitudeUkf12d g;
  EXPECT_EQ(g.configure(c), Status::InvalidArgument);
}

TEST(UkfNumerics, NanAndMissingInputsAreGatedNeverPropagated) {
  auto f = make<est::AttitudeUkf12f>();
  ASSERT_EQ(f.init(Quatf::identity(), Vec3f(0.01f, 0, 0), 0), Status::Ok);
  UkfInput<float> in;
  in.dt_s = 1.0f;
  in.sun_fresh = in.mag_fresh = in.gyro_fresh = true;
  in.sun_B = Vec3f(NAN, 0, 1);
  in.sun_N = Vec3f(0, 0, 1);
  in.mag_B_nT = Vec3f(INFINITY, 1, 0);
  in.mag_N_nT = Vec3f(20000, 0, 0);
  in.omega_meas_B = Vec3f(0, NAN, 0);
  in.torque_B = Vec3f(NAN, 0, 0);
  for (int k = 0; k < 20; ++k) {
    const Status s = f.step(in);
    EXPECT_EQ(s, Status::Numerical);
    const auto& o = f.output().value;
    EXPECT_TRUE(o.faults & est::kUkfFaultInputNonFinite);
    EXPECT_EQ(o.blocks, 0);
    EXPECT_TRUE(std::isfinite(o.q_BN.norm()));
    EXPECT_TRUE(o.omega_BN_B.allFinite());
    EXPECT_TRUE(o.p_diag.allFinite());
    EXPECT_TRUE(o.residual.allFinite());
  }
  EXPECT_EQ(f.output().value.fault_count, 20u);
  EXPECT_GT(f.covariance()(0, 0), 1e-3f);  // predict only: covariance grew
  // dt NaN: nominal dt used, flagged.
  UkfInput<float> in2;
  in2.dt_s = NAN;
  EXPECT_EQ(f.step(in2), Status::Numerical);
  EXPECT_TRUE(f.output().value.faults & est::kUkfFaultInputNonFinite);
  // Eclipse and "no new sample" gate silently (not a fault).
  UkfInput<float> in3;
  in3.sun_fresh = true;
  in3.eclipse = true;
  in3.sun_B = Vec3f(0, 0, 1);
  in3.sun_N = Vec3f(0, 0, 1);
  EXPECT_EQ(f.step(in3), Status::Ok);
  EXPECT_EQ(f.output().value.blocks, 0);
}

TEST(UkfNumerics, CholeskyFailureResetsCovarianceKeepsState) {
  auto f = make<est::AttitudeUkf12f>();
  const Quatf q0 = from_axis_angle(Vec3f(0, 1, 0), 0.5f);
  ASSERT_EQ(f.init(q0, Vec3f::Zero(), 0), Status::Ok);
  Eigen::Matrix<float, 12, 12> bad = Eigen::Matrix<float, 12, 12>::Identity();
  bad(0, 0) = -1.0f;  // indefinite
  ASSERT_EQ(f.set_covariance(bad), Status::Ok);
  Eigen::Matrix<float, 12, 12> nan = bad;
  nan(1, 1) = NAN;
  EXPECT_EQ(f.set_covariance(nan), Status::InvalidArgument);
  UkfInput<float> in;
  in.dt_s = 1.0f;
  EXPECT_EQ(f.step(in), Status::Numerical);
  const auto& o = f.output().value;
  EXPECT_TRUE(o.faults & est::kUkfFaultCholP);
  EXPECT_EQ(o.p_reset_count, 1u);
  EXPECT_LT(angle_between(o.q_BN, q0), 1e-4f);          // state kept (ω = 0)
  EXPECT_NEAR(f.covariance()(0, 0), 1.2535e-3f, 5e-6f);  // P0 (+Q) propagated one step
  EXPECT_TRUE(f.output().valid);
}

TEST(UkfNumerics, NotInitialisedAndUntrustedWahba) {
  est::AttitudeUkf6f f;
  UkfInput<float> in;
  EXPECT_EQ(f.step(in), Status::NotReady);
  EXPECT_FALSE(f.output().valid);
  ASSERT_EQ(f.configure(UkfConfig<float>{}), Status::Ok);
  EXPECT_EQ(f.step(in), Status::NotReady);
  est::WahbaSolution<float> w;  // default: TooFewVectors
  EXPECT_EQ(f.init_from_wahba(w, Vec3f::Zero(), 0), Status::NotReady);
  w.status = est::PointSolution::Trusted;
  w.q_BN = from_axis_angle(Vec3f(1, 0, 0), 0.2f);
  EXPECT_EQ(f.init_from_wahba(w, Vec3f(0.01f, 0, 0), 5), Status::Ok);
  EXPECT_LT(angle_between(f.output().value.q_BN, w.q_BN), 1e-6f);
  EXPECT_EQ(f.output().t_us, 5u);
  UkfConfig<float> bad;
  bad.inertia_C(0, 0) = -1.0f;
  EXPECT_EQ(f.configure(bad), Status::InvalidArgument);
  EXPECT_FALSE(f.initialised());
}

TEST(UkfNumerics, BiasMemorySurvivesOffOn) {
  auto f = make<est::AttitudeUkf12d>();
  est::UkfBiasMemory<double> mem;
  mem.mag_bias_B_nT = Vec3d(5000, 1000, -3000);
  mem.gyro_bias_B = Vec3d(0.003, 0.003, 0.003);
  mem.valid = true;
  ASSERT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0, &mem), Status::Ok);
  const auto m2 = f.bias_memory();
  EXPECT_TRUE(m2.valid);
  EXPECT_LT((m2.mag_bias_B_nT - mem.mag_bias_B_nT).norm(), 1e-9);
  EXPECT_LT((m2.gyro_bias_B - mem.gyro_bias_B).norm(), 1e-12);
  f.stop();
  EXPECT_FALSE(f.output().valid);
  EXPECT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0, &m2), Status::Ok);
  EXPECT_LT((f.output().value.mag_bias_B_nT - mem.mag_bias_B_nT).norm(), 1e-9);
  // Wahba init removes the remembered gyro bias from the measured rate.
  est::WahbaSolution<double> w;
  w.status = est::PointSolution::Trusted;
  ASSERT_EQ(f.init_from_wahba(w, Vec3d(0.013, 0.003, 0.003), 0, &m2), Status::Ok);
  EXPECT_LT((f.output().value.omega_BN_B - Vec3d(0.01, 0, 0)).norm(), 1e-12);
}

TEST(UkfNumerics, CrfRotationIsTransparentForOutputs) {
  // With ^c q ≠ identity, init then output must return the same q_BN, ω_BN_B, biases (SBRF).
  UkfConfig<double> c;
  c.use_crf = true;
  c.q_CB = from_euler123(Vec3d(0.1, -0.2, 0.3));
  auto f = make<est::AttitudeUkf12d>(c);
  const Quatd q = from_euler123(Vec3d(1.0, 0.5, -2.0));
  const Vec3d w(0.01, -0.02, 0.03);
  est::UkfBiasMemory<double> mem;
  mem.mag_bias_B_nT = Vec3d(100, 200, 300);
  mem.valid = true;
  ASSERT_EQ(f.init(q, w, 0, &mem), Status::Ok);
  EXPECT_LT(angle_between(f.output().value.q_BN, q), 1e-12);
  EXPECT_LT((f.output().value.omega_BN_B - w).norm(), 1e-15);
  EXPECT_LT((f.output().value.mag_bias_B_nT - mem.mag_bias_B_nT).norm(), 1e-9);
}

}  // namespace

namespace {

// One sun-only step from the identity with a sun measurement 1° off: returns the filter.
est::AttitudeUkf6d sun_step(const Vec3d& sun_var_B, const UkfConfig<double>& c = {}) {
  auto f = make<est::AttitudeUkf6d>(c);
  EXPECT_EQ(f.init(Quatd::identity(), Vec3d::Zero(), 0), Status::Ok);
  UkfInput<double> in;
  in.dt_s = 1.0;
  in.sun_N = Vec3d(1, 0, 0);
  in.sun_B = Vec3d(std::cos(deg2rad(1.0)), std::sin(deg2rad(1.0)), 0);
  in.sun_fresh = true;
  in.sun_var_B = sun_var_B;
  EXPECT_EQ(f.step(in), Status::Ok);
  return f;
}

}  // namespace

TEST(UkfNumerics, PerStepSunVarianceReplacesTheConfiguredR) {
  // sun_var_B equal to the configured R gives the configured update exactly; a per-axis
  // variance on y only changes the y innovation variance by the difference (Pzz_yy = HPHᵀ + R).
  const double r = UkfConfig<double>{}.r_diag[0];
  const auto a = sun_step(Vec3d::Zero());
  const auto b = sun_step(Vec3d(r, r, r));
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(b.covariance()(i, i), a.covariance()(i, i), 1e-15) << i;
  EXPECT_NEAR(b.output().value.q_BN.z, a.output().value.q_BN.z, 1e-15);
  const auto c = sun_step(Vec3d(r, 0.25, r));
  EXPECT_NEAR(c.output().value.innovation_var(1) - a.output().value.innovation_var(1), 0.25 - r, 1e-12);
  EXPECT_NEAR(c.output().value.innovation_var(2), a.output().value.innovation_var(2), 1e-12);
  // the y residual (1° about z) is then nearly ignored: gain ratio ≈ (P + r)/(P + 0.25)
  const double za = a.output().value.q_BN.z, zc = c.output().value.q_BN.z;
  EXPECT_GT(std::fabs(za), 0.3 * deg2rad(0.5));
  const double p_yy = a.output().value.innovation_var(1) - r;
  EXPECT_NEAR(zc / za, (p_yy + r) / (p_yy + 0.25), 0.02);
  // unusable (a zero or NaN entry): the configured R
  const auto d = sun_step(Vec3d(0.25, 0.0, 0.25));
  const auto e = sun_step(Vec3d(0.25, std::numeric_limits<double>::quiet_NaN(), 0.25));
  EXPECT_NEAR(d.output().value.innovation_var(1), a.output().value.innovation_var(1), 1e-15);
  EXPECT_NEAR(e.output().value.innovation_var(1), a.output().value.innovation_var(1), 1e-15);
  EXPECT_EQ(e.output().value.faults, 0);
}

TEST(UkfNumerics, PriorAttitudeIsFreeOfTheStepsGyro) {
  // q_prior_BN is the attitude propagated from the last posterior (step 1.5): two filters in the
  // same state that see different gyro samples have the same prior but different posteriors
  // (the gyro moves q through the attitude-rate covariance, ½ dt P_ωω after the predict). The
  // residual-dipole regressor relies on this (firmware/adcs2/estimation_task.cpp). With a CRF
  // rotation, so the prior comes out in SBRF like q_BN; reference: q0 turned by ω0 dt (the
  // Euler dynamics and the sigma-point mean move it by 1.3e-5 rad; the gyro step by 5e-3).
  UkfConfig<double> c;
  c.use_crf = true;
  c.q_CB = from_euler123(Vec3d(0.1, -0.2, 0.3));
  const Quatd q0 = from_euler123(Vec3d(1.0, 0.5, -2.0));
  const Vec3d w0(0.01, -0.02, 0.005);
  est::AttitudeUkf12d::Estimate out[2];
  for (int k = 0; k < 2; ++k) {
    auto f = make<est::AttitudeUkf12d>(c);
    ASSERT_EQ(f.init(q0, w0, 0), Status::Ok);
    UkfInput<double> in;
    in.dt_s = 1.0;
    in.gyro_fresh = true;
    in.omega_meas_B = w0 + Vec3d(k == 0 ? 0.0 : 0.01, 0.0, 0.0);
    ASSERT_EQ(f.step(in), Status::Ok);
    out[k] = f.output().value;
  }
  const Quatd q_ref = normalized(compose(from_rotation_vector(Vec3d(w0 * 1.0)), q0));
  std::printf("prior vs q0 turned by w0 dt: %.3g rad; prior 0 vs 1: %.3g rad; posterior 0 vs 1: %.3g rad\n",
              angle_between(out[0].q_prior_BN, q_ref), angle_between(out[0].q_prior_BN, out[1].q_prior_BN),
              angle_between(out[0].q_BN, out[1].q_BN));
  EXPECT_LT(angle_between(out[0].q_prior_BN, q_ref), 1e-4);
  EXPECT_LT(angle_between(out[0].q_prior_BN, out[1].q_prior_BN), 1e-12);
  EXPECT_GT(angle_between(out[0].q_BN, out[1].q_BN), 1e-3);
}
