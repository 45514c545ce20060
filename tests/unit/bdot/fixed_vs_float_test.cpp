// Float (ADCS2) and Q fixed point (ADCS1) instantiations agree within the quantisation bound
// of docs/BDOT.md §"Quantisation bound", over random field sequences.
//
// Both receive identical inputs (the Q16 value, exactly representable as float). Bound:
//   SVF  |Δy| <= E_y = (2^-16 + Δa·Y + Δb·DX + 3·2^-24·Y) / (1 − a)
//        (two Q16 product roundings per step; coefficient differences Δa, Δb; float rounding)
//   law  |Δm| <= g·E_y + Δg·|y| + 2^-25 + 2^-24·|m|
//        Δg = |Δcd| (constant) or |Δk|/b2 + g·(2^-5/b2 + 2^-22) + 2^-25 (k/|B|² schedule,
//        |B|² rounded to Q4 in the 32-bit division)
//   duty |Δduty| <= 1 count (rounding of the last step) + 1000·(Δm·R/(n_w A)) < 2
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "control/bdot/scaling.hpp"
#include "tests/unit/bdot/sim_helpers.hpp"

namespace adcs::control::bdot {
namespace {

using testsim::kDeg;
using testsim::Quatd;
using testsim::Vec3d;

struct Stats {
  double max_dy = 0, max_dm = 0, max_bound_y = 0, max_bound_m = 0, max_m = 0;
  int max_dduty = 0;
};

void run_sequence(const BdotConfig<float>& cf, const BdotConfig<QB>& cq, unsigned seed, Stats& st) {
  Bdot<float> f;
  Bdot<QB> q;
  ASSERT_EQ(f.configure(cf), Status::Ok);
  ASSERT_EQ(q.configure(cq), Status::Ok);
  const ScalingConfig<float> sf = ScalingConfig<float>::seed();
  const ScalingConfig<QB> sq = ScalingConfig<QB>::seed();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> n01(0.0, 1.0);
  // Random inertial field 18..48 uT, random spin axis, rate up to 12 deg/s, noise 0.1 uT.
  Vec3d b_N(u(rng), u(rng), u(rng));
  b_N = b_N.normalized() * (18.0 + 30.0 * (0.5 + 0.5 * u(rng)));
  const Vec3d w = Vec3d(u(rng), u(rng), u(rng)).normalized() * (12.0 * (0.5 + 0.5 * u(rng)) * kDeg);
  Quatd att{};
  const double a = q.svf_pole().to_double();
  const double da = std::fabs(a - static_cast<double>(f.svf_pole()));
  const double db = std::fabs(q.svf_gain().to_double() - static_cast<double>(f.svf_gain()));
  const double dcd = std::fabs(cq.cd.to_double() - static_cast<double>(cf.cd));
  const double dk = std::fabs(cq.k_sched.to_double() - static_cast<double>(cf.k_sched));
  double Y = 0, DX = 0;
  bool prev_glitched = false;
  Vec3d x_prev(0, 0, 0);
  for (int k = 0; k < 3000; ++k) {
    const Vec3d b_B = math::rotate(att, b_N);
    MagSample<QB> sqs;
    MagSample<float> sfs;
    Vec3d xq;
    for (int i = 0; i < 3; ++i) {
      // 1 % glitches of ±40 uT exercise the outlier path (identical decisions expected).
      const double glitch = (k % 97 == 13 && i == k % 3) ? (k % 2 ? 40.0 : -40.0) : 0.0;
      sqs.b_B_uT[i] = QB::from_double(b_B[i] + 0.1 * n01(rng) + glitch);
      sfs.b_B_uT[i] = static_cast<float>(sqs.b_B_uT[i].to_double());  // exact
      xq[i] = sqs.b_B_uT[i].to_double();
    }
    sqs.valid = sfs.valid = true;
    // DX: largest step the filter sees. A replaced sample is the median of the last 5, so
    // its step to the neighbours spans at most N/2 + 1 = 3 nominal steps: DX = 3·max nominal.
    const bool glitched = (k % 97 == 13);
    if (k > 0 && !glitched && !prev_glitched) {
      DX = std::max(DX, 3.0 * (xq - x_prev).cwiseAbs().maxCoeff());
    }
    prev_glitched = glitched;
    x_prev = xq;
    const TimeUs t = static_cast<TimeUs>(k) * 100000U;
    const auto of = f.step(sfs, t);
    const auto oq = q.step(sqs, t);
    ASSERT_EQ(of.verdict, oq.verdict) << k;
    att = math::propagate(att, w, 0.1);
    if (!of.m_B.valid) continue;
    const double g = static_cast<double>(of.gain);
    const double b2 = std::max(xq.squaredNorm(), 100.0);
    const double dg = cf.schedule == GainSchedule::kConstant
                          ? dcd
                          : dk / b2 + g * (std::pow(2.0, -5) / b2 + std::pow(2.0, -22)) + std::pow(2.0, -25);
    for (int i = 0; i < 3; ++i) {
      Y = std::max(Y, std::fabs(static_cast<double>(of.b_dot_B.value[i])));
    }
    const double ey = (std::pow(2.0, -16) + da * Y + db * DX + 3 * std::pow(2.0, -24) * Y) / (1 - a);
    st.max_bound_y = std::max(st.max_bound_y, ey);
    for (int i = 0; i < 3; ++i) {
      const double yf = static_cast<double>(of.b_dot_B.value[i]);
      const double dy = std::fabs(oq.b_dot_B.value[i].to_double() - yf);
      ASSERT_LE(dy, ey) << "step " << k << " axis " << i;
      st.max_dy = std::max(st.max_dy, dy);
      const double mf = static_cast<double>(of.m_B.value[i]);
      const double dm = std::fabs(oq.m_B.value[i].to_double() - mf);
      const double em = g * ey + dg * std::fabs(yf) + std::pow(2.0, -25) + std::pow(2.0, -24) * std::fabs(mf);
      ASSERT_LE(dm, em) << "step " << k << " axis " << i;
      st.max_dm = std::max(st.max_dm, dm);
      st.max_bound_m = std::max(st.max_bound_m, em);
      st.max_m = std::max(st.max_m, std::fabs(mf));
    }
    const CoilCommand cfc = scale<float>(of.m_B.value, sf);
    const CoilCommand cqc = scale<QB>(oq.m_B.value, sq);
    for (int i = 0; i < 3; ++i) {
      const int dd = std::abs(static_cast<int>(cfc.duty_per_10k[i]) - static_cast<int>(cqc.duty_per_10k[i]));
      ASSERT_LE(dd, 1) << k;
      st.max_dduty = std::max(st.max_dduty, dd);
    }
  }
  EXPECT_GT(q.faults().outliers, 20U);  // the glitches were seen and replaced ...
  EXPECT_EQ(q.faults().outliers, f.faults().outliers);  // ... identically
}

TEST(FixedVsFloat, SeedConfigWithinBound) {
  Stats st;
  for (unsigned s = 1; s <= 20; ++s) run_sequence(BdotConfig<float>::seed(), BdotConfig<QB>::seed(), s, st);
  std::printf("seed: max|dBdot| %.3g uT/s (bound %.3g), max|dm| %.3g A m2 (bound %.3g, |m| <= %.3g), max|dduty| %d\n",
              st.max_dy, st.max_bound_y, st.max_dm, st.max_bound_m, st.max_m, st.max_dduty);
}

TEST(FixedVsFloat, DesignedConfigWithinBound) {
  Stats st;
  for (unsigned s = 101; s <= 120; ++s) run_sequence(BdotConfig<float>::designed(), BdotConfig<QB>::designed(), s, st);
  std::printf("designed: max|dBdot| %.3g uT/s (bound %.3g), max|dm| %.3g A m2 (bound %.3g, |m| <= %.3g), max|dduty| %d\n",
              st.max_dy, st.max_bound_y, st.max_dm, st.max_bound_m, st.max_m, st.max_dduty);
}

}  // namespace
}  // namespace adcs::control::bdot
