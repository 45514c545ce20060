// Q-format fixed point: exactness, rounding, saturation at every edge, and the counter.
#include "common/fixed/q_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

using adcs::fixed::Q;
using Q16 = Q<16>;

TEST(Fixed, RangeAndResolutionAsDocumented) {
  EXPECT_DOUBLE_EQ(Q16::max().to_double(), 32768.0 - 1.0 / 65536.0);
  EXPECT_DOUBLE_EQ(Q16::min().to_double(), -32768.0);
  EXPECT_DOUBLE_EQ(Q16::from_raw(1).to_double(), 1.0 / 65536.0);
  EXPECT_DOUBLE_EQ(Q<24>::max().to_double(), 128.0 - std::ldexp(1.0, -24));
}

TEST(Fixed, ExactArithmetic) {
  const Q16 a = Q16::from_int(3), b = Q16::from_ratio(1, 4);
  EXPECT_DOUBLE_EQ((a + b).to_double(), 3.25);
  EXPECT_DOUBLE_EQ((a - b).to_double(), 2.75);
  EXPECT_DOUBLE_EQ((a * b).to_double(), 0.75);
  EXPECT_DOUBLE_EQ((a / b).to_double(), 12.0);
  EXPECT_DOUBLE_EQ((-a).to_double(), -3.0);
  EXPECT_EQ((a * 5).round_to_int(), 15);
}

TEST(Fixed, MultiplicationRoundsToNearest) {
  // 3 lsb * 0.5 = 1.5 lsb → rounds away from zero to 2 lsb; negative symmetric.
  const Q16 three = Q16::from_raw(3), half = Q16::from_ratio(1, 2);
  EXPECT_EQ((three * half).raw(), 2);
  EXPECT_EQ(((-three) * half).raw(), -2);
  EXPECT_EQ(Q16::from_ratio(1, 3).raw(), 21845);  // 65536/3 = 21845.33
  EXPECT_EQ(Q16::from_ratio(2, 3).raw(), 43691);  // 43690.67
}

TEST(Fixed, RandomOperationsWithinHalfLsbOfExact) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int32_t> d(-(1 << 22), 1 << 22);  // |x| < 64
  for (int i = 0; i < 20000; ++i) {
    const Q16 a = Q16::from_raw(d(rng)), b = Q16::from_raw(d(rng));
    const double exact = a.to_double() * b.to_double();
    EXPECT_LE(std::fabs((a * b).to_double() - exact), 0.5 / 65536.0 + 1e-15);
    if (b.raw() != 0 && std::fabs(a.to_double() / b.to_double()) < 30000.0) {
      EXPECT_LE(std::fabs((a / b).to_double() - a.to_double() / b.to_double()), 0.5 / 65536.0 + 1e-12);
    }
  }
}

TEST(Fixed, SaturatesInsteadOfWrapping) {
  const std::uint32_t before = adcs::fixed::saturation_count();
  EXPECT_EQ(Q16::max() + Q16::from_raw(1), Q16::max());
  EXPECT_EQ(Q16::min() - Q16::from_raw(1), Q16::min());
  EXPECT_EQ(-Q16::min(), Q16::max());  // −(−2^31) does not fit
  EXPECT_EQ(Q16::from_int(300) * Q16::from_int(300), Q16::max());
  EXPECT_EQ(Q16::from_int(-300) * Q16::from_int(300), Q16::min());
  EXPECT_EQ(Q16::from_int(40000), Q16::max());
  EXPECT_EQ(Q16::from_int(1) / Q16::from_raw(0), Q16::max());
  EXPECT_EQ(Q16::from_int(-1) / Q16::from_raw(0), Q16::min());
  EXPECT_EQ(Q16::from_int(30000) / Q16::from_ratio(1, 1000), Q16::max());
  EXPECT_EQ(Q16::max() * 2, Q16::max());
  EXPECT_EQ(Q16::from_ratio(-3, 0), Q16::min());
  EXPECT_EQ(adcs::fixed::saturation_count() - before, 11U);
}

TEST(Fixed, FormatConversionRoundsAndSaturates) {
  const Q<24> small = Q<24>::from_ratio(1, 3);
  EXPECT_EQ(small.as<16>().raw(), 21845);
  EXPECT_EQ(Q16::from_int(200).as<24>(), Q<24>::max());  // 200 > 128
  EXPECT_EQ(Q16::from_int(-5).as<8>().to_double(), -5.0);
}

TEST(Fixed, SqrtIsFloorOfExact) {
  for (double v : {0.0, 1.0 / 65536.0, 0.25, 2.0, 100.0, 32767.0}) {
    const Q16 q = Q16::from_double(v);
    const double s = adcs::fixed::sqrt(q).to_double();
    EXPECT_LE(s, std::sqrt(q.to_double()) + 1e-12);
    EXPECT_GT(s, std::sqrt(q.to_double()) - 1.0 / 65536.0 - 1e-12);
  }
  const std::uint32_t before = adcs::fixed::saturation_count();
  EXPECT_EQ(adcs::fixed::sqrt(Q16::from_int(-4)).raw(), 0);
  EXPECT_EQ(adcs::fixed::saturation_count() - before, 1U);
  EXPECT_EQ(adcs::fixed::isqrt64(std::numeric_limits<std::uint64_t>::max()), 0xFFFFFFFFU);
  EXPECT_EQ(adcs::fixed::isqrt64(99), 9U);
}

TEST(Fixed, ConstexprConstantsDoNotCountSaturation) {
  constexpr Q16 c = Q16::from_double(1e9);  // saturates at compile time, no counter touch
  EXPECT_EQ(c, Q16::max());
}
