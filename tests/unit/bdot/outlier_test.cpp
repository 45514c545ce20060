// Outlier detection/replacement before the SVF (seed 001 §7.3): moving-window median.
#include <gtest/gtest.h>

#include <cmath>

#include "control/bdot/bdot.hpp"

namespace adcs::control::bdot {
namespace {

TEST(Outlier, SpikeReplacedByMedianNominalUntouched) {
  OutlierFilter<float> f;
  f.configure(5, 10.0f);
  const float xs[] = {20.0f, 20.5f, 21.0f, 21.5f, 22.0f};
  for (float x : xs) {
    const auto r = f.apply({x, -x, 5.0f});
    EXPECT_EQ(r.replaced, 0);
    EXPECT_EQ(r.x.x, x);  // warm-up and nominal data pass unaltered
  }
  const auto r = f.apply({80.0f, -22.5f, 5.0f});  // glitch on x only
  EXPECT_EQ(r.replaced, 0b001);
  EXPECT_EQ(r.x.x, 21.0f);   // median of {20, 20.5, 21, 21.5, 22}
  EXPECT_EQ(r.x.y, -22.5f);  // other axes unaltered
  const auto r2 = f.apply({22.5f, -23.0f, 5.0f});
  EXPECT_EQ(r2.replaced, 0);  // the window did not absorb the spike
  EXPECT_EQ(r2.x.x, 22.5f);
}

TEST(Outlier, PersistentStepIsAcceptedAfterHalfWindow) {
  OutlierFilter<QB> f;
  f.configure(5, QB::from_int(10));
  for (int k = 0; k < 5; ++k) {
    (void)f.apply({QB::from_int(20), QB::from_int(0), QB::from_int(30)});
  }
  // A real step of +40 uT (e.g. magnetometer switch): replaced twice (N/2 = 2), then accepted.
  for (int k = 0; k < 2; ++k) {
    const auto r = f.apply({QB::from_int(60), QB::from_int(0), QB::from_int(30)});
    EXPECT_EQ(r.replaced, 0b001) << k;
    EXPECT_EQ(r.x.x, QB::from_int(20));
  }
  const auto r = f.apply({QB::from_int(60), QB::from_int(0), QB::from_int(30)});
  EXPECT_EQ(r.reseeded, 0b001);
  EXPECT_EQ(r.x.x, QB::from_int(60));
  const auto r2 = f.apply({QB::from_int(61), QB::from_int(0), QB::from_int(30)});
  EXPECT_EQ(r2.replaced, 0);
}

TEST(Outlier, DisabledThresholdPassesEverything) {
  OutlierFilter<float> f;
  f.configure(3, 0.0f);
  for (int k = 0; k < 10; ++k) {
    const float x = (k % 2) ? 100.0f : -100.0f;
    EXPECT_EQ(f.apply({x, x, x}).x.x, x);
  }
}

TEST(Outlier, BdotCountsAndFilterSeesMedian) {
  Bdot<float> c;
  BdotConfig<float> cfg = BdotConfig<float>::seed();
  ASSERT_EQ(c.configure(cfg), Status::Ok);
  TimeUs t = 0;
  for (int k = 0; k < 20; ++k, t += 100000) {
    MagSample<float> s{{20.0f + 0.01f * k, 10.0f, -30.0f}, true};
    (void)c.step(s, t);
  }
  MagSample<float> glitch{{120.0f, 10.0f, -30.0f}, true};
  const auto out = c.step(glitch, t);
  EXPECT_EQ(out.verdict, SampleVerdict::kReplaced);
  EXPECT_EQ(c.faults().outliers, 1U);
  // Ḃ stays near the true 0.1 uT/s instead of the 100 uT / 0.1 s spike.
  EXPECT_LT(std::fabs(out.b_dot_B.value.x), 1.0f);
}

}  // namespace
}  // namespace adcs::control::bdot
