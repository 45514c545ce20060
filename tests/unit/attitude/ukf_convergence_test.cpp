// UKF convergence on the synthetic one-orbit scenario (ukf_scenario.hpp), approximating seed
// 001 Table 6.2: Wahba (SVD) initialisation, 1 Hz, one RK4 sub-step, seed Q/R/P0.
// Windows as in Table 6.2: 1 = 0–1000 s, 2 = 1001 s – eclipse entry, 3 = eclipse + 5 s,
// 4 = after. "max" is the seed's metric (largest absolute 1-2-3 Euler-angle error, see
// ARCHITECTURE.md Known traps); p95 is of the rotation angle. Measured numbers are printed
// ("MEASURED ...") and recorded as test properties.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/attitude/attitude_ukf.hpp"
#include "estimation/attitude/wahba.hpp"
#include "tests/unit/attitude/ukf_scenario.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;
using attitude_test::Sample;
using attitude_test::Scenario;
using attitude_test::ScenarioOptions;

struct Window {
  double max_euler_deg = 0;
  std::vector<double> ang_deg;
  double p95() {
    if (ang_deg.empty()) return 0;
    std::sort(ang_deg.begin(), ang_deg.end());
    return ang_deg[static_cast<size_t>(0.95 * double(ang_deg.size() - 1))];
  }
};

struct RunResult {
  Window w[4];
  Vec3d mag_bias_nT = Vec3d::Zero(), gyro_bias = Vec3d::Zero();
  bool spd_always = true, finite_always = true, wahba_init = false;
  double eclipse_in = 0, eclipse_out = 0;
  int faults = 0;
  int p_not_spd_steps = 0;  // P itself (after the update) not SPD; the filter factors P + Q
};

template <class T, bool kBias>
RunResult run(const ScenarioOptions& so, double t_end = 6000.0) {
  Scenario sc(so);
  est::AttitudeUkf<T, kBias> f;
  RunResult rr;
  EXPECT_EQ(f.configure(est::UkfConfig<T>{}), Status::Ok);
  bool in_ecl = false, ecl_seen = false;
  for (int k = 0; k <= int(t_end); ++k) {
    const Sample m = sc.sample_and_advance(1.0);
    if (m.eclipse && !ecl_seen) { ecl_seen = true; rr.eclipse_in = m.t_s; }
    if (!m.eclipse && in_ecl) rr.eclipse_out = m.t_s;
    in_ecl = m.eclipse;
    if (!f.initialised()) {
      // Table 6.1 step 0.1: Wahba with the seed weights σ⁻² (§6.2.2).
      est::VectorObservation<T> o[2];
      o[0].b_B = m.sun_B_meas.cast<T>(); o[0].r_N = m.sun_N.cast<T>();
      o[0].weight = T(1 / 0.0034); o[0].valid = !m.eclipse;
      o[1].b_B = m.mag_B_meas_nT.cast<T>(); o[1].r_N = m.mag_N_nT.cast<T>();
      o[1].weight = T(1 / 0.0027); o[1].valid = true;
      const auto w = est::wahba_svd(o, 2);
      if (f.init_from_wahba(w, m.gyro_meas.cast<T>(), TimeUs(k) * 1000000u) == Status::Ok) {
        rr.wahba_init = true;
      }
      continue;
    }
    est::UkfInput<T> in;
    in.t_us = TimeUs(k) * 1000000u;
    in.dt_s = T(1);
    in.sun_B = m.sun_B_meas.cast<T>(); in.sun_N = m.sun_N.cast<T>();
    in.sun_fresh = true; in.eclipse = m.eclipse;
    in.mag_B_nT = m.mag_B_meas_nT.cast<T>(); in.mag_N_nT = m.mag_N_nT.cast<T>();
    in.mag_fresh = true;
    in.omega_meas_B = m.gyro_meas.cast<T>(); in.gyro_fresh = true;
    in.torque_B = m.torque_known_B.cast<T>();
    // The estimate refers to the measurement time; the truth sample of this step is m.
    if (f.step(in) != Status::Ok) ++rr.faults;
    const auto& o = f.output().value;
    const Quatd qe = o.q_BN.template cast<double>();
    const double ang = rad2deg(angle_between(qe, m.q_BN));
    const Vec3d eul = to_euler123(attitude_error(qe, m.q_BN));
    const int wi = m.t_s <= 1000 ? 0 : (!ecl_seen ? 1 : (m.eclipse || m.t_s <= rr.eclipse_out + 5 || rr.eclipse_out == 0) ? 2 : 3);
    rr.w[wi].max_euler_deg = std::max(rr.w[wi].max_euler_deg, rad2deg(eul.cwiseAbs().maxCoeff()));
    rr.w[wi].ang_deg.push_back(ang);
    using MatLd = Eigen::Matrix<double, est::AttitudeUkf<T, kBias>::L, est::AttitudeUkf<T, kBias>::L>;
    const MatLd P = f.covariance().template cast<double>();
    MatLd Q = MatLd::Zero();
    for (int i = 0; i < est::AttitudeUkf<T, kBias>::L; ++i) Q(i, i) = double(est::UkfConfig<T>{}.q_diag[i]);
    const Eigen::LLT<MatLd> llt(P + Q);
    if (llt.info() != Eigen::Success || (P - P.transpose()).norm() > 1e-12 * P.norm()) rr.spd_always = false;
    if (Eigen::LLT<MatLd>(P).info() != Eigen::Success) ++rr.p_not_spd_steps;
    if (!std::isfinite(qe.norm()) || !o.omega_BN_B.allFinite()) rr.finite_always = false;
    rr.mag_bias_nT = o.mag_bias_B_nT.template cast<double>();
    rr.gyro_bias = o.gyro_bias_B.template cast<double>();
  }
  return rr;
}

void report(const char* name, RunResult& r) {
  std::printf("MEASURED %s: eclipse %.0f-%.0f s; max Euler err [deg] W1 %.2f W2 %.2f W3 %.2f W4 %.2f;"
              " p95 angle [deg] W1 %.2f W2 %.2f W3 %.2f W4 %.2f; b_mag [nT] (%.0f %.0f %.0f);"
              " b_gyro [deg/s] (%.3f %.3f %.3f); steps with P not SPD %d\n",
              name, r.eclipse_in, r.eclipse_out, r.w[0].max_euler_deg, r.w[1].max_euler_deg,
              r.w[2].max_euler_deg, r.w[3].max_euler_deg, r.w[0].p95(), r.w[1].p95(), r.w[2].p95(),
              r.w[3].p95(), r.mag_bias_nT.x(), r.mag_bias_nT.y(), r.mag_bias_nT.z(),
              rad2deg(r.gyro_bias.x()), rad2deg(r.gyro_bias.y()), rad2deg(r.gyro_bias.z()),
              r.p_not_spd_steps);
  ::testing::Test::RecordProperty(std::string(name) + "_W2_max_deg", std::to_string(r.w[1].max_euler_deg));
  ::testing::Test::RecordProperty(std::string(name) + "_W3_max_deg", std::to_string(r.w[2].max_euler_deg));
}

TEST(UkfConvergence, NoBiasFilterUnbiasedSensorsDouble) {
  // Table 6.2 row 2 (seed: 3.73 / 2.67 / 6.10 / 2.59 deg).
  ScenarioOptions so;
  so.mag_bias_nT.setZero();
  so.gyro_bias.setZero();
  RunResult r = run<double, false>(so);
  report("ukf6_double_nobias", r);
  ASSERT_TRUE(r.wahba_init);
  EXPECT_TRUE(r.spd_always);
  EXPECT_TRUE(r.finite_always);
  EXPECT_GT(r.eclipse_in, 1800.0);
  // Measured (seed 1, gcc 12 -O0 ASan): p95 2.25 / 2.86 deg sunlit, max 4.14 / 3.59 deg,
  // eclipse max 13.1 deg. Bounds: measured + ~50 %.
  EXPECT_LT(r.w[1].p95(), 3.5);
  EXPECT_LT(r.w[3].p95(), 4.5);
  EXPECT_LT(r.w[1].max_euler_deg, 6.0);
  EXPECT_LT(r.w[3].max_euler_deg, 6.0);
  EXPECT_LT(r.w[2].max_euler_deg, 20.0);
}

TEST(UkfConvergence, BiasFilterBiasedSensorsDoubleAndFloat) {
  // Table 6.2 row 5 (seed: 12.16 / 3.26 / 8.80 / 4.09 deg), injected (5,1,−3) µT, 0.2°/s.
  ScenarioOptions so;
  RunResult rd = run<double, true>(so);
  report("ukf12_double_biased", rd);
  RunResult rf = run<float, true>(so);
  report("ukf12_float_biased", rf);
  for (RunResult* r : {&rd, &rf}) {
    ASSERT_TRUE(r->wahba_init);
    EXPECT_TRUE(r->spd_always);
    EXPECT_TRUE(r->finite_always);
    EXPECT_EQ(r->faults, 0);
    // Measured (seed 1, double and float alike): p95 2.61 / 3.24 deg sunlit, max 3.73 /
    // 3.91 deg (seed Table 6.2: 3.26 / 4.09), eclipse max 28.9 deg (seed 8.80: open point).
    EXPECT_LT(r->w[1].p95(), 4.0);
    EXPECT_LT(r->w[3].p95(), 4.5);
    EXPECT_LT(r->w[1].max_euler_deg, 6.0);
    EXPECT_LT(r->w[3].max_euler_deg, 6.0);
    EXPECT_LT(r->w[2].max_euler_deg, 40.0);
    // Measured b_gyro (0.199, 0.204, 0.201) deg/s, b_mag (4907, 454, −3124) nT.
    EXPECT_LT((r->gyro_bias - so.gyro_bias).cwiseAbs().maxCoeff(), deg2rad(0.02));
    EXPECT_LT((r->mag_bias_nT - so.mag_bias_nT).cwiseAbs().maxCoeff(), 1500.0);
  }
}

}  // namespace
