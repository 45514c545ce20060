// Time-varying LQR (control/pointing/lqr.hpp, docs/POINTING.md "Session 5"):
//  * the linear model A against a central finite difference of the nonlinear truth
//    (pointing_sim.hpp rigid body + gravity gradient on the circular orbit, orbit frame in double);
//  * the discretisation against an RK4 integration of ẋ = A x;
//  * the float sweep for a constant field against the DARE solution from a long iteration in
//    double, and that solution's closed loop inside the unit circle.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "control/pointing/lqr.hpp"
#include "tests/unit/pointing/pointing_sim.hpp"

namespace adcs::control::pointing {
namespace {

using math::Mat3d;
using testsim::Quatd;
using testsim::Vec3d;
using Mat6d = Mat6<double>;
using Vec6d = Vec6<double>;

using testsim::dcm_ON;

// The reference W fixed in the orbit frame (q_WO; identity: nadir) at time t.
Mat3d dcm_WN(const Quatd& q_WO, double t) { return math::to_dcm(q_WO) * dcm_ON(t); }
Vec3d omega_WN_W(const Quatd& q_WO) { return math::rotate(q_WO, Vec3d(0, -testsim::mean_motion(), 0)); }

// x = (vee of the skew part of dcm_BW ≈ δθ to O(|δθ|³), ω_BN − dcm_BW ω_WN_W).
Vec6d state_of(const testsim::Body& b, double t, const Quatd& q_WO) {
  const Mat3d c_BW = math::to_dcm(b.q_BN) * dcm_WN(q_WO, t).transpose();
  const Mat3d s = 0.5 * (c_BW.transpose() - c_BW);
  Vec6d x;
  x << s(2, 1), s(0, 2), s(1, 0), b.w_B - c_BW * omega_WN_W(q_WO);
  return x;
}

testsim::Body body_at(const Vec6d& x, double t, const Quatd& q_WO) {
  testsim::Body b;
  const Quatd q_BW = math::from_small_angle_error(Vec3d(x.head<3>()));
  b.q_BN = math::compose(q_BW, math::from_dcm(dcm_WN(q_WO, t)));
  b.w_B = x.tail<3>() + math::to_dcm(q_BW) * omega_WN_W(q_WO);
  return b;
}

void step_gg(testsim::Body& b, double t, double dt) {
  Vec3d r, v;
  testsim::orbit(t, r, v);
  const Vec3d rb = math::rotate(b.q_BN, r).normalized();
  const double n = testsim::mean_motion();
  b.step(3 * n * n * rb.cross(b.J.cwiseProduct(rb)), dt);
}

// ẋ by central difference: propagate ±dt (RK4 with a negative step runs backwards).
Vec6d xdot_fd(const Vec6d& x, double t, double dt, const Quatd& q_WO) {
  testsim::Body fwd = body_at(x, t, q_WO), bwd = body_at(x, t, q_WO);
  step_gg(fwd, t, dt);
  step_gg(bwd, t, -dt);
  return (state_of(fwd, t + dt, q_WO) - state_of(bwd, t - dt, q_WO)) / (2 * dt);
}

// Jacobian of the truth about x = 0 (W need not be an equilibrium: the central difference in x
// cancels the constant torque there); entries O(1) (kinematics), O(n) and O(n²) ≈ 1e-6 are
// compared against 1e-3 relative of their row's scale.
Mat6d expect_model_matches_truth(const Quatd& q_WO) {
  const testsim::Body ref;
  const Mat6d A = lqr_nadir_A<double>(ref.J, testsim::mean_motion(), math::to_dcm(q_WO));
  const double t = 1234.0, eps = 1e-4, dt = 0.5;
  Mat6d A_fd;
  for (int i = 0; i < 6; ++i) {
    const double e = i < 3 ? eps : eps * testsim::mean_motion();  // δω at the orbit-rate scale
    Vec6d xp = Vec6d::Zero(), xm = Vec6d::Zero();
    xp[i] = e;
    xm[i] = -e;
    A_fd.col(i) = (xdot_fd(xp, t, dt, q_WO) - xdot_fd(xm, t, dt, q_WO)) / (2 * e);
  }
  for (int r = 0; r < 6; ++r) {
    const double scale = A_fd.row(r).cwiseAbs().maxCoeff();
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(A(r, c), A_fd(r, c), 1e-3 * scale + 1e-12) << "A(" << r << "," << c << ")";
    }
  }
  return A_fd;
}

TEST(PointingLqr, LinearModelMatchesFiniteDifferenceOfTheTruth) {
  const Mat6d A_fd = expect_model_matches_truth(Quatd{});
  const double n2 = testsim::mean_motion() * testsim::mean_motion();
  // Pitch stiffness 3n²(J_x − J_z)/J_y (restoring: negative) and roll 4n²(J_y − J_z)/J_x.
  EXPECT_NEAR(A_fd(4, 1), -3 * n2 * (0.0022 - 0.0017) / 0.0022, 1e-3 * n2);
  EXPECT_NEAR(A_fd(3, 0), -4 * n2 * (0.0022 - 0.0017) / 0.0022, 1e-3 * n2);
}

// A capture waypoint (lqr_waypoint): W = O turned 120° about a skew axis, no equilibrium.
TEST(PointingLqr, LinearModelAboutAWaypointMatchesTheTruth) {
  const Quatd q_WO = math::from_axis_angle<double>(Vec3d(1, 2, -1).normalized(), 2.0944);
  const Mat6d A_fd = expect_model_matches_truth(q_WO);
  // The gravity-gradient/gyroscopic block differs from nadir's: the test sees the rotation.
  const Mat6d A_nadir = lqr_nadir_A<double>(testsim::Body{}.J, testsim::mean_motion());
  const double n2 = testsim::mean_motion() * testsim::mean_motion();
  EXPECT_GT((A_fd.block<3, 3>(3, 0) - A_nadir.block<3, 3>(3, 0)).cwiseAbs().maxCoeff(), 0.1 * n2);
}

TEST(PointingLqr, WaypointIsOneStepCloserOnTheShortestRotation) {
  const float step = 0.349F;  // 20° (LqrConfig::designed)
  const Quatf q_BO = math::from_axis_angle<float>(Vec3f(0.0F, 0.6F, 0.8F), 2.5F);
  const Quatf q_WO = lqr_waypoint(q_BO, step);
  EXPECT_NEAR(math::angle_between(q_WO, Quatf{}), 2.5F - step, 1e-4F);  // from O
  EXPECT_NEAR(math::angle_between(q_BO, q_WO), step, 1e-4F);            // from B: on the geodesic
  // Inverted (180°, the gravity-gradient equilibrium the PD could not leave): still a step.
  const Quatf q_inv = math::from_axis_angle<float>(Vec3f(1.0F, 0.0F, 0.0F), 3.14159F);
  EXPECT_NEAR(math::angle_between(lqr_waypoint(q_inv, step), Quatf{}), 3.14159F - step, 1e-3F);
  // Within one step of O, or the capture off: nadir itself.
  const Quatf near = math::from_axis_angle<float>(Vec3f(0.0F, 0.0F, 1.0F), 0.3F);
  EXPECT_EQ(math::angle_between(lqr_waypoint(near, step), Quatf{}), 0.0F);
  EXPECT_EQ(math::angle_between(lqr_waypoint(q_BO, 0.0F), Quatf{}), 0.0F);
}

// lqr_pointing_step about a waypoint table: the body on W at W's rate needs no torque, the
// error reported is the one to nadir; a relative rate above linear_rate_max hands over to the PD.
TEST(PointingLqr, StepFollowsTheTableWaypointAndGatesTheRate) {
  const PointingConfig cfg = PointingConfig::designed();
  const LqrConfig lc = LqrConfig::designed();
  const Quatf q_WO = math::from_axis_angle<float>(Vec3f(1.0F, 0.0F, 0.0F), 1.2F);
  LqrGainTable table;
  const auto field = [](int) { return Vec3f(20e-6F, 5e-6F, 30e-6F); };
  ASSERT_EQ(lqr_sweep(lc, cfg.inertia_B, 0, field, table, q_WO), Status::Ok);
  StampedReference nadir;
  nadir.valid = true;
  nadir.value.q_RN = math::from_axis_angle<float>(Vec3f(0.0F, 0.0F, 1.0F), 0.4F);
  nadir.value.omega_RN_R = Vec3f(0.0F, -1.0854e-3F, 0.0F);
  PointingInput in;
  in.q_BN = math::compose(q_WO, nadir.value.q_RN);
  in.omega_BN_B = math::rotate(q_WO, nadir.value.omega_RN_R);
  in.b_B_uT = Vec3f(20.0F, 5.0F, 30.0F);
  in.t_us = 1'000'000;
  in.valid = true;
  const PointingOutput on = lqr_pointing_step(cfg, lc, table, in, nadir);
  EXPECT_TRUE(on.linear);
  EXPECT_NEAR(on.error_rad, 1.2F, 1e-4F);
  EXPECT_LT(on.tau_des_B.norm(), 1e-12F);
  // A body on nadir is 1.2 rad (69°) from this table's W: beyond the handover, the PD.
  PointingInput at_nadir = in;
  at_nadir.q_BN = nadir.value.q_RN;
  at_nadir.omega_BN_B = nadir.value.omega_RN_R;
  EXPECT_FALSE(lqr_pointing_step(cfg, lc, table, at_nadir, nadir).linear);
  // On W but turning 0.3°/s relative (limit 0.25°/s): the PD.
  in.omega_BN_B += Vec3f(0.0F, 0.0F, 0.3F * 0.0174533F);
  EXPECT_FALSE(lqr_pointing_step(cfg, lc, table, in, nadir).linear);
  in.omega_BN_B -= Vec3f(0.0F, 0.0F, 0.1F * 0.0174533F);  // 0.2°/s: the LQR
  EXPECT_TRUE(lqr_pointing_step(cfg, lc, table, in, nadir).linear);
}

TEST(PointingLqr, DiscretisationMatchesRk4OfTheLinearModel) {
  const Mat6d A = lqr_nadir_A<double>(Vec3d(0.0022, 0.0022, 0.0017), testsim::mean_motion());
  const double h = 10.0;
  Mat6d phi, psi;
  lqr_discretise<double>(A, h, phi, psi);
  // Columns of e^{Ah} and ∫e^{As}ds by RK4 on ẋ = A x (and ẏ = x) with 1000 steps.
  Mat6d phi_rk = Mat6d::Identity(), psi_rk = Mat6d::Zero();
  const double d = h / 1000;
  for (int k = 0; k < 1000; ++k) {
    const Mat6d k1 = A * phi_rk, k2 = A * (phi_rk + 0.5 * d * k1), k3 = A * (phi_rk + 0.5 * d * k2),
                k4 = A * (phi_rk + d * k3);
    psi_rk += d / 6 * (phi_rk + 2 * (phi_rk + 0.5 * d * k1) + 2 * (phi_rk + 0.5 * d * k2) + phi_rk + d * k3);
    phi_rk += d / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  EXPECT_LT((phi - phi_rk).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((psi - psi_rk).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(PointingLqr, ConstantFieldSweepConvergesToTheDare) {
  const LqrConfig lc = LqrConfig::designed();
  const Vec3d J(0.0022, 0.0022, 0.0017);
  const Vec3d b_T = Vec3d(0.3, 0.5, 0.8).normalized() * 30e-6;
  // Reference: the Riccati recursion in double iterated to a fixed point (≤ 50 000 steps).
  const Mat6d A = lqr_nadir_A<double>(J, double(lc.n_rad_s));
  Mat6d phi, psi;
  lqr_discretise<double>(A, double(lc.step_s), phi, psi);
  const Mat63<double> gam = psi * lqr_nadir_B<double>(J, b_T);
  Mat6d Q = Mat6d::Zero();
  Q.diagonal() << 1, 1, 1, 1e4, 1e4, 1e4;
  Q *= double(lc.q_theta);
  Q.diagonal().tail<3>() *= double(lc.q_omega) / 1e4 / double(lc.q_theta);
  EXPECT_EQ(lc.q_omega_roll_yaw_factor, 3.0F);  // the preset (docs/POINTING.md "Session 13")
  Q(3, 3) *= 3.0;  // roll and yaw rate weights, written out: the sweep must use them
  Q(5, 5) *= 3.0;
  const Mat3d R = Mat3d::Identity() * double(lc.r_m);
  Mat6d P = Q;
  Mat36<double> K;
  double last_change = 1;
  for (int k = 0; k < 50000 && last_change > 1e-13; ++k) {
    const Mat6d P0 = P;
    K = lqr_riccati_step<double>(phi, gam, Q, R, P);
    last_change = (P - P0).cwiseAbs().maxCoeff() / P.cwiseAbs().maxCoeff();
  }
  ASSERT_LE(last_change, 1e-13) << "the double iteration did not converge";
  // DARE residual of the fixed point, written out independently of lqr_riccati_step.
  const Mat6d res = phi.transpose() * P * phi - P -
                    phi.transpose() * P * gam * (R + gam.transpose() * P * gam).inverse() * gam.transpose() * P * phi + Q;
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-9 * P.cwiseAbs().maxCoeff());
  const Eigen::EigenSolver<Mat6d> es(phi - gam * K);
  const double rho = es.eigenvalues().cwiseAbs().maxCoeff();
  std::printf("DARE closed loop spectral radius %.6f per %.0f s (slowest time constant %.0f s)\n", rho,
              double(lc.step_s), -double(lc.step_s) / std::log(rho));
  EXPECT_LT(rho, 1.0);
  // Float sweep over the maximal horizon (7200 s) with the same constant field: the first gain.
  LqrConfig lcl = lc;
  lcl.horizon_steps = kLqrMaxHorizon;
  LqrGainTable table;
  ASSERT_EQ(lqr_sweep(lcl, J.cast<float>(), 0, [&](int) { return Vec3f(b_T.cast<float>()); }, table), Status::Ok);
  ASSERT_EQ(table.count, kLqrGainSlots);
  const double rel = (table.K[0].cast<double>() - K).cwiseAbs().maxCoeff() / K.cwiseAbs().maxCoeff();
  std::printf("float sweep vs double DARE gain: max relative difference %.2e\n", rel);
  EXPECT_LT(rel, 2e-2);
}

TEST(PointingLqr, GainTableLookupAndInvalidInput) {
  LqrConfig lc = LqrConfig::designed();
  LqrGainTable table;
  const auto field = [](int k) { return Vec3f(20e-6F, 1e-7F * float(k), 10e-6F); };
  ASSERT_EQ(lqr_sweep(lc, Vec3f(0.0022F, 0.0022F, 0.0017F), 5'000'000, field, table), Status::Ok);
  EXPECT_EQ(lqr_gain_at(table, 4'999'999), nullptr);
  EXPECT_EQ(lqr_gain_at(table, 5'000'000), &table.K[0]);
  EXPECT_EQ(lqr_gain_at(table, 5'000'000 + 19'999'999), &table.K[1]);
  EXPECT_EQ(lqr_gain_at(table, 5'000'000 + 320'000'000), nullptr);
  lc.horizon_steps = kLqrMaxHorizon + 1;
  EXPECT_EQ(lqr_sweep(lc, Vec3f(0.0022F, 0.0022F, 0.0017F), 0, field, table), Status::InvalidArgument);
  EXPECT_FALSE(table.valid);
  for (const float f : {0.0F, -1.0F, float(NAN), float(INFINITY)}) {
    LqrConfig bad = LqrConfig::designed();
    bad.q_omega_roll_yaw_factor = f;
    EXPECT_EQ(lqr_sweep(bad, Vec3f(0.0022F, 0.0022F, 0.0017F), 0, field, table), Status::InvalidArgument) << f;
  }
}

// Truth-state harness (pointing_sim.hpp): the LQR (PD above the 40° handover) against the PD
// preset from random detumbled starts and from 5° off the orbit frame (docs/POINTING.md
// "Session 5"). CI: the 5° start over one orbit (Debug + ASan: the sweeps dominate);
// ADCS_VERIFY=1: also seeds 1-20 from random detumbled starts, 3 orbits (summary lines). ADCS_LQR_WEIGHTS
// "q_theta q_omega r_m horizon" overrides the preset for sweeps.
TEST(PointingLqr, ClosedLoopOnTheTrueStateBeatsThePd) {
  const PointingConfig cfg = PointingConfig::designed();
  LqrConfig lc = LqrConfig::designed();
  if (const char* w = std::getenv("ADCS_LQR_WEIGHTS"); w != nullptr) {
    std::sscanf(w, "%f %f %f %d", &lc.q_theta, &lc.q_omega, &lc.r_m, &lc.horizon_steps);
  }
  const char* verify = std::getenv("ADCS_VERIFY");
  const bool full = verify != nullptr && verify[0] == '1';
  const unsigned seeds = full ? 20U : 0U;
  const double orbits5 = full ? 3.0 : 1.0;
  const testsim::Vec3d m_pm(0, 0, -0.003);
  int acquired[2] = {0, 0};
  double worst_s[2] = {0, 0}, worst_e[2] = {0, 0}, mean_acq[2] = {0, 0};
  for (unsigned seed = 1; seed <= seeds; ++seed) {
    const char* tl = std::getenv("ADCS_LQR_PRED_TILT_DEG");
    const double tilt = tl != nullptr ? std::atof(tl) : 0.0;
    const testsim::Result r[2] = {testsim::run_nadir(cfg, seed),
                                  testsim::run_nadir(cfg, seed, 3.0, 4.0, m_pm, -1.0, &lc, tilt)};
    for (int j = 0; j < 2; ++j) {
      std::printf("%s seed %u: acquisition %.0f s, sunlit 2sig %.2f, eclipse 2sig %.2f, max %.2f deg, %.1f mW\n",
                  j == 0 ? "PD " : "LQR", seed, r[j].acquisition_s, r[j].two_sigma_sunlit_deg,
                  r[j].two_sigma_eclipse_deg, r[j].max_deg, r[j].total_mW);
      if (r[j].acquisition_s >= 0) {
        ++acquired[j];
        mean_acq[j] += r[j].acquisition_s;
        worst_s[j] = std::max(worst_s[j], r[j].two_sigma_sunlit_deg);
        worst_e[j] = std::max(worst_e[j], r[j].two_sigma_eclipse_deg);
      }
      EXPECT_LE(r[j].total_mW, 65.0);
    }
    // Measured: PD 18 897 s, 9.19 / 7.35°; LQR (session-7 weights, 40° handover) 12 569 s,
    // 5.37 / 1.47° (session 5, 20° handover and its weights: 16 855 s, 0.67 / 0.17°; the 40°
    // handover with the session-5 weights: 18 279 s, 6.97 / 3.30°).
    if (seed == 1) {
      ASSERT_GE(r[1].acquisition_s, 0.0);
      EXPECT_LT(r[1].acquisition_s, r[0].acquisition_s);
      EXPECT_LE(r[1].two_sigma_sunlit_deg, 6.0);
      EXPECT_LT(r[1].two_sigma_sunlit_deg, 0.7 * r[0].two_sigma_sunlit_deg);
      EXPECT_LE(r[1].two_sigma_eclipse_deg, 2.0);
    }
  }
  for (int j = 0; j < 2 && full; ++j) {
    std::printf("%s %u seeds: acquired %d, mean acquisition %.0f s, worst 2sig sunlit %.2f / eclipse %.2f deg\n",
                j == 0 ? "PD " : "LQR", seeds, acquired[j], acquired[j] > 0 ? mean_acq[j] / acquired[j] : -1.0,
                worst_s[j], worst_e[j]);
  }
  // From 5° off the orbit frame at orbit rate. Measured over 1 orbit: PD 4.84 / 1.28°, LQR
  // 3.85 / 0.14°; over 3 orbits: PD 4.24 / 1.20°, LQR 2.24 / 0.13° (session-7 weights; the
  // session-5 weights gave 3.42 / 0.38° and 1.19 / 0.35°, but fewer Monte Carlo runs met the
  // requirement with the estimator in the loop: docs/POINTING.md "Session 7").
  const testsim::Result p5 = testsim::run_nadir(cfg, 1, orbits5, 4.0, m_pm, 5.0);
  const testsim::Result l5 = testsim::run_nadir(cfg, 1, orbits5, 4.0, m_pm, 5.0, &lc);
  // Model error: the predicted field turned by 15° (the centred dipole vs IGRF differ by ≈ 10°
  // in direction at 630 km). Measured over 1 orbit: 3.93 / 0.55°, max 4.80°.
  const testsim::Result t5 = testsim::run_nadir(cfg, 1, orbits5, 4.0, m_pm, 5.0, &lc, 15.0);
  std::printf("5 deg start, prediction turned 15 deg: LQR sunlit 2sig %.2f eclipse %.2f max %.2f deg\n",
              t5.two_sigma_sunlit_deg, t5.two_sigma_eclipse_deg, t5.max_deg);
  EXPECT_LE(t5.max_deg, 5.0);
  std::printf("5 deg start: PD sunlit 2sig %.2f eclipse %.2f max %.2f; LQR sunlit 2sig %.2f eclipse %.2f max %.2f deg\n",
              p5.two_sigma_sunlit_deg, p5.two_sigma_eclipse_deg, p5.max_deg, l5.two_sigma_sunlit_deg,
              l5.two_sigma_eclipse_deg, l5.max_deg);
  EXPECT_LE(l5.two_sigma_sunlit_deg, full ? 2.6 : 4.2);
  EXPECT_LE(l5.two_sigma_eclipse_deg, 0.6);
  EXPECT_LT(l5.two_sigma_sunlit_deg, (full ? 0.6 : 0.85) * p5.two_sigma_sunlit_deg);
  EXPECT_LT(l5.two_sigma_eclipse_deg, 0.5 * p5.two_sigma_eclipse_deg);
  EXPECT_LE(l5.max_deg, 5.0);
}

}  // namespace
}  // namespace adcs::control::pointing
