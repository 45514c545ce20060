// Bad input: NaN / Inf / out-of-range / implausibly small field, stuck sensor, missing sample,
// time gap, time going backwards. Each is rejected and counted; the dipole is held for
// hold_steps then zeroed; the command never exceeds the coil limits (random garbage).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tests/unit/bdot/sim_helpers.hpp"

namespace adcs::control::bdot {
namespace {

using testsim::to_d;

// Feeds a ramping (tumbling-like) field so the dipole is non-zero; returns last output.
template <class S>
BdotOutput<S> warm(Bdot<S>& c, TimeUs& t, int n = 30) {
  BdotOutput<S> out{};
  for (int k = 0; k < n; ++k, t += 100000) {
    const double ph = 0.02 * static_cast<double>(t / 100000);
    MagSample<S> s;
    s.b_B_uT = {testsim::from_d<typename Num<S>::Field>(30.0 * std::cos(ph)),
                testsim::from_d<typename Num<S>::Field>(30.0 * std::sin(ph)),
                testsim::from_d<typename Num<S>::Field>(10.0)};
    s.valid = true;
    out = c.step(s, t);
  }
  return out;
}

template <class S>
double mx(const BdotOutput<S>& o) { return to_d(o.m_B.value.x); }

TEST(Faults, NanInfRangeAndSmallNormRejectedHeldThenZeroed) {
  Bdot<float> c;
  ASSERT_EQ(c.configure(BdotConfig<float>::seed()), Status::Ok);
  TimeUs t = 0;
  const auto good = warm(c, t);
  ASSERT_TRUE(good.m_B.valid);
  ASSERT_NE(mx(good), 0.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const MagSample<float> bad[] = {{{nan, 1, 1}, true}, {{20, inf, 1}, true}, {{20, 1, 250}, true}, {{0.5f, 0.5f, 0.5f}, true}};
  for (int k = 0; k < 4; ++k, t += 100000) {
    const auto o = c.step(bad[k], t);
    EXPECT_EQ(o.verdict, SampleVerdict::kInvalid) << k;
    EXPECT_FALSE(o.m_B.valid);
    if (k < 2) {
      EXPECT_EQ(mx(o), mx(good)) << k;  // held (hold_steps = 2)
    } else {
      EXPECT_EQ(mx(o), 0.0) << k;       // then zeroed
    }
  }
  EXPECT_EQ(c.faults().invalid, 4U);
  // Recovery: next good sample is a gap (> 150 ms) -> re-seeded, then valid again.
  TimeUs t2 = t;
  const auto o = warm(c, t2, 3);
  EXPECT_TRUE(o.m_B.valid);
  EXPECT_EQ(c.faults().gaps, 1U);
}

template <class S>
void stuck_case() {
  Bdot<S> c;
  ASSERT_EQ(c.configure(BdotConfig<S>::seed()), Status::Ok);  // stuck after 10 identical
  TimeUs t = 0;
  (void)warm(c, t);
  MagSample<S> s;
  s.b_B_uT = {testsim::from_d<typename Num<S>::Field>(25.0), testsim::from_d<typename Num<S>::Field>(-5.0),
              testsim::from_d<typename Num<S>::Field>(12.0)};
  s.valid = true;
  int stuck = 0;
  for (int k = 0; k < 15; ++k, t += 100000) {
    const auto o = c.step(s, t);
    if (o.verdict == SampleVerdict::kStuck) {
      ++stuck;
      EXPECT_FALSE(o.m_B.valid);
      if (k >= 9 + 2) {
        EXPECT_EQ(mx(o), 0.0);
      }
    }
  }
  EXPECT_EQ(stuck, 6);  // samples 10..15 of the identical run
  EXPECT_EQ(c.faults().stuck, 6U);
}
TEST(Faults, StuckSensorFloat) { stuck_case<float>(); }
TEST(Faults, StuckSensorFixed) { stuck_case<QB>(); }

TEST(Faults, MissingSampleAndGapAndBackwardsTime) {
  Bdot<QB> c;
  ASSERT_EQ(c.configure(BdotConfig<QB>::seed()), Status::Ok);
  TimeUs t = 0;
  const auto good = warm(c, t);
  MagSample<QB> missing{};  // valid = false
  const auto o1 = c.step(missing, t);
  EXPECT_EQ(o1.verdict, SampleVerdict::kMissing);
  EXPECT_EQ(o1.m_B.value, good.m_B.value);  // held
  EXPECT_FALSE(o1.m_B.valid);
  t += 100000;
  // Next sample 200 ms after the last accepted one: gap -> filter re-seeded, zero dipole.
  MagSample<QB> s{{QB::from_int(30), QB::from_int(1), QB::from_int(10)}, true};
  const auto o2 = c.step(s, t);
  EXPECT_EQ(o2.verdict, SampleVerdict::kSeeded);
  EXPECT_EQ(o2.m_B.value, Vec3T<Num<QB>::Dipole>{});
  EXPECT_EQ(c.faults().missing, 1U);
  EXPECT_EQ(c.faults().gaps, 1U);
  // Same or earlier time: rejected.
  const auto o3 = c.step(s, t);
  EXPECT_EQ(o3.verdict, SampleVerdict::kOutOfOrder);
  EXPECT_EQ(c.faults().out_of_order, 1U);
}

template <class S>
void garbage_case() {
  Bdot<S> c;
  BdotConfig<S> cfg = BdotConfig<S>::designed();
  cfg.outlier_threshold_uT = {};  // let everything through to the law
  ASSERT_EQ(c.configure(cfg), Status::Ok);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-255.0, 255.0);
  std::uniform_int_distribution<int> kind(0, 9);
  const double lim = to_d(cfg.m_max_B.x) + 1e-9;
  TimeUs t = 0;
  for (int k = 0; k < 20000; ++k) {
    MagSample<S> s;
    for (int i = 0; i < 3; ++i) s.b_B_uT[i] = testsim::from_d<typename Num<S>::Field>(u(rng));
    s.valid = kind(rng) != 0;
    t += (kind(rng) == 1) ? 300000 : 100000;
    const auto o = c.step(s, t);
    for (int i = 0; i < 3; ++i) {
      ASSERT_LE(std::fabs(to_d(o.m_B.value[i])), lim) << k;
    }
  }
}
TEST(Faults, GarbageNeverExceedsCoilLimitFloat) { garbage_case<float>(); }
TEST(Faults, GarbageNeverExceedsCoilLimitFixed) { garbage_case<QB>(); }

TEST(Faults, UnconfiguredAndBadConfig) {
  Bdot<float> c;
  const auto o = c.step({{20, 0, 0}, true}, 0);
  EXPECT_EQ(o.verdict, SampleVerdict::kNotConfigured);
  EXPECT_EQ(o.m_B.value, Vec3T<float>{});
  BdotConfig<float> cfg = BdotConfig<float>::seed();
  cfg.wc_rad_s = 0.0f;
  EXPECT_EQ(c.configure(cfg), Status::InvalidArgument);
  cfg = BdotConfig<float>::seed();
  cfg.outlier_window = 12;
  EXPECT_EQ(c.configure(cfg), Status::InvalidArgument);
  BdotConfig<QB> q = BdotConfig<QB>::designed();
  q.k_sched = Num<QB>::Gain::from_int(20);  // beyond the Q28 numerator of gain_over_b2()
  Bdot<QB> cq;
  EXPECT_EQ(cq.configure(q), Status::InvalidArgument);
}

}  // namespace
}  // namespace adcs::control::bdot
