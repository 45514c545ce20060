// Tuned ADCS2 configuration (estimation/attitude/ukf_tuning.hpp) on the synthetic one-orbit
// scenario (ukf_scenario.hpp, seed Table 6.2 biases): gyro sampled at 10 Hz and averaged over
// each 1 Hz filter step, permanent magnet modelled in the filter. Checks the issue-G goals
// (p95 ≤ 1.5° sunlit / ≤ 3° eclipse, max ≤ 3° / 6°, convergence below 5° within 300 s)
// without sensor displacement, and regression bounds (measured + margin) with the 1° sensor
// displacement and with a 3 % inertia error (gyro-propagation variant). Angles = rotation
// angle of the error quaternion; windows: sunlit after 1000 s, eclipse incl. 5 s after exit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "estimation/attitude/attitude_ukf.hpp"
#include "estimation/attitude/ukf_tuning.hpp"
#include "estimation/attitude/wahba.hpp"
#include "tests/unit/attitude/ukf_scenario.hpp"

namespace {

using namespace adcs;
using namespace adcs::math;
using attitude_test::Sample;
using attitude_test::Scenario;
using attitude_test::ScenarioOptions;

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * double(v.size() - 1))];
}

struct Result {
  std::vector<double> sunlit, eclipse;
  double conv_s = -1;  // last time the error was ≥ 5°
  Vec3d gyro_bias = Vec3d::Zero(), mag_bias_nT = Vec3d::Zero();
  std::vector<double> rate_err;  // [deg/s] |ω̂ − ω| after 1000 s
  int faults = 0;
  bool finite = true;
};

template <class T>
Result run(const ScenarioOptions& so, bool gyro_prop, double t_end = 6000.0, bool tell_dipole = false) {
  constexpr int kSub = 10;  // gyro samples per 1 Hz step
  Scenario sc(so);
  est::AttitudeUkf<T, true> f;
  EXPECT_EQ(f.configure(est::ukf_config_tuned<T>(kSub, Vec3<T>(T(0), T(0), T(0.003)), gyro_prop)),
            Status::Ok);
  Result r;
  Vec3d gsum = Vec3d::Zero();
  int ng = 0;
  double ecl_out = -1;
  bool in_ecl = false;
  for (int n = 0; n <= int(t_end) * kSub; ++n) {
    const Sample m = sc.sample_and_advance(1.0 / kSub);
    gsum += m.gyro_meas;
    ++ng;
    if (n % kSub != 0) continue;
    const int k = n / kSub;
    const Vec3d g = gsum / ng;  // mean of the samples of (t−1 s, t]
    gsum.setZero();
    ng = 0;
    if (in_ecl && !m.eclipse) ecl_out = m.t_s;
    in_ecl = m.eclipse;
    if (!f.initialised()) {
      est::VectorObservation<T> o[2];
      o[0].b_B = m.sun_B_meas.cast<T>(); o[0].r_N = m.sun_N.cast<T>();
      o[0].weight = T(1 / 0.0034); o[0].valid = !m.eclipse;
      o[1].b_B = m.mag_B_meas_nT.cast<T>(); o[1].r_N = m.mag_N_nT.cast<T>();
      o[1].weight = T(1 / 0.0027); o[1].valid = true;
      (void)f.init_from_wahba(est::wahba_svd(o, 2), g.cast<T>(), TimeUs(k) * 1000000u);
      continue;
    }
    est::UkfInput<T> in;
    in.t_us = TimeUs(k) * 1000000u;
    in.dt_s = T(1);
    in.sun_B = m.sun_B_meas.cast<T>(); in.sun_N = m.sun_N.cast<T>();
    in.sun_fresh = true; in.eclipse = m.eclipse;
    in.mag_B_nT = m.mag_B_meas_nT.cast<T>(); in.mag_N_nT = m.mag_N_nT.cast<T>();
    in.mag_fresh = true;
    in.omega_meas_B = g.cast<T>(); in.gyro_fresh = true;
    if (tell_dipole) in.dipole_B = so.coil_dipole_B.cast<T>();
    if (f.step(in) != Status::Ok) ++r.faults;
    const auto& o = f.output().value;
    const Quatd qe = o.q_BN.template cast<double>();
    if (!std::isfinite(qe.norm())) r.finite = false;
    const double ang = rad2deg(angle_between(qe, m.q_BN));
    if (ang >= 5.0) r.conv_s = m.t_s;
    if (m.t_s <= 1000) continue;
    r.rate_err.push_back(rad2deg((o.omega_BN_B.template cast<double>() - m.omega_BN_B).norm()));
    ((m.eclipse || (ecl_out > 0 && m.t_s <= ecl_out + 5)) ? r.eclipse : r.sunlit).push_back(ang);
    r.gyro_bias = o.gyro_bias_B.template cast<double>();
    r.mag_bias_nT = o.mag_bias_B_nT.template cast<double>();
  }
  return r;
}

void print(const char* name, const Result& r) {
  std::printf("MEASURED %s: sunlit p95 %.2f max %.2f | eclipse p95 %.2f max %.2f [deg] | "
              "converged (<5 deg for good) at %.0f s | b_gyro (%.3f %.3f %.3f) deg/s | "
              "b_mag (%.0f %.0f %.0f) nT\n",
              name, pct(r.sunlit, 0.95), pct(r.sunlit, 1.0), pct(r.eclipse, 0.95), pct(r.eclipse, 1.0),
              r.conv_s, rad2deg(r.gyro_bias.x()), rad2deg(r.gyro_bias.y()), rad2deg(r.gyro_bias.z()),
              r.mag_bias_nT.x(), r.mag_bias_nT.y(), r.mag_bias_nT.z());
}

TEST(UkfTuned, MeetsIssueGoalsWithBiasesDoubleAndFloat) {
  for (unsigned seed : {1u, 2u, 3u}) {
    ScenarioOptions so;
    so.seed = seed;
    Result rd = run<double>(so, false);
    print(("tuned_double_seed" + std::to_string(seed)).c_str(), rd);
    Result rf = run<float>(so, false);
    print(("tuned_float_seed" + std::to_string(seed)).c_str(), rf);
    for (const Result* r : {&rd, &rf}) {
      EXPECT_TRUE(r->finite);
      EXPECT_EQ(r->faults, 0);
      ASSERT_GT(r->eclipse.size(), 1500u);  // the 35-min eclipse is in the run
      // Issue G acceptance (seed Table 6.2 conditions without displacement).
      EXPECT_LE(pct(r->sunlit, 0.95), 1.5);
      EXPECT_LE(pct(r->eclipse, 0.95), 3.0);
      EXPECT_LE(pct(r->sunlit, 1.0), 3.0);
      EXPECT_LE(pct(r->eclipse, 1.0), 6.0);
      EXPECT_LE(r->conv_s, 300.0);
      // Biases: injected 0.2 °/s and (5, 1, −3) µT.
      EXPECT_LT((r->gyro_bias - so.gyro_bias).cwiseAbs().maxCoeff(), deg2rad(0.01));
      EXPECT_LT((r->mag_bias_nT - so.mag_bias_nT).cwiseAbs().maxCoeff(), 600.0);
    }
  }
}

TEST(UkfTuned, SensorDisplacementAndInertiaErrorRegression) {
  ScenarioOptions so;
  so.sun_displacement = from_axis_angle(Vec3d(1, 0, 0), deg2rad(1.0));
  so.mag_displacement = from_axis_angle(Vec3d(0, 1, 1).normalized(), deg2rad(1.0));
  Result rd = run<double>(so, false);
  print("tuned_displaced", rd);
  // Regression bounds (measured + ~30 %, see docs/ATTITUDE.md): the 1° displacements are an
  // unobservable systematic error the filter cannot remove.
  EXPECT_LE(pct(rd.sunlit, 0.95), 2.0);
  EXPECT_LE(pct(rd.eclipse, 0.95), 3.0);
  so.J_B = Vec3d(0.0017 * 1.03, 0.0022 * 0.97, 0.0022 * 1.015).asDiagonal();
  Result rm = run<double>(so, false);
  print("tuned_displaced_inertia3pct_dynamics", rm);
  Result rg = run<double>(so, true);
  print("tuned_displaced_inertia3pct_gyroprop", rg);
  // Gyro propagation does not use the inertia: its errors stay at the gyro noise floor.
  EXPECT_LE(pct(rg.sunlit, 0.95), 2.5);
  EXPECT_LE(pct(rg.eclipse, 0.95), 4.0);
  EXPECT_LE(rg.conv_s, 300.0);
  EXPECT_EQ(rg.faults, 0);
}

}  // namespace

namespace {

// Actuation input (UkfInput::dipole_B, issue H): the truth holds coils that cancel the magnet
// (net dipole 0, as the pointing loop does). Told the coil dipole, the filter's dynamics match
// the truth; not told, it predicts the magnet's ~1e-7 N m torque, which the gyro bias
// absorbs, and the rate estimate drifts (the session-3 pointing defect, docs/POINTING.md).
TEST(UkfTuned, CoilDipoleInputKeepsTheRateWhenCoilsCancelTheMagnet) {
  ScenarioOptions so;
  so.coil_dipole_B = Vec3d(0, 0, -0.003);
  const Result told = run<float>(so, false, 4000.0, true);
  const Result blind = run<float>(so, false, 4000.0, false);
  print("coils cancel the magnet, dipole input", told);
  print("coils cancel the magnet, no dipole input", blind);
  std::printf("MEASURED rate error p95: told %.4f, blind %.4f deg/s\n", pct(told.rate_err, 0.95), pct(blind.rate_err, 0.95));
  EXPECT_LE(pct(told.sunlit, 0.95), 1.5);        // the issue-G goal holds with the coils on
  EXPECT_LE(pct(told.rate_err, 0.95), 0.03);     // [deg/s]
  EXPECT_GE(pct(blind.rate_err, 0.95), 2.0 * pct(told.rate_err, 0.95));  // the input matters
}

}  // namespace
