// TLE epoch -> split Julian date and TLE age. References: IAU SOFA iauCal2jd via
// python3-erfa (values quoted per case), and python3-sgp4 2.15 jdsatepoch/jdsatepochF for
// the verification-set epochs.
#include <gtest/gtest.h>

#include <cstring>

#include "estimation/sgp4/tle.hpp"
#include "estimation/sgp4/tle_epoch.hpp"

namespace adcs::est {
namespace {

constexpr const char* kL1 = "1 32788U 08021F   09279.82913737  .00000416  00000-0  59418-4 0  4779";
constexpr const char* kL2 = "2 32788  97.9326 342.7215 0016322  34.9001 325.3249 14.81792083 77983";

// Line 1 of AAUSAT-II with the epoch field (cols 19-32) replaced and the checksum fixed.
struct Line {
  char c[70];
};
Line with_epoch(const char* epoch14) {
  Line l{};
  std::memcpy(l.c, kL1, 69);
  std::memcpy(l.c + 18, epoch14, 14);
  l.c[68] = static_cast<char>('0' + tle_checksum(l.c));
  return l;
}

Tle parse_epoch(const char* epoch14) {
  const Line l = with_epoch(epoch14);
  Tle t{};
  const TleParseResult r = parse_tle(l.c, kL2, t);
  EXPECT_TRUE(r.ok()) << epoch14 << ": " << r.field_name() << " " << r.reason;
  return t;
}

TEST(TleEpoch, AausatEpoch) {
  // 09279.82913737: day 279 of 2009 = 6 Oct 2009; erfa.cal2jd(2009,10,6) = 2455110.5.
  // (The issue text quotes JD 2455108.32913737; that is 3 days early: 2455108.5 is 3 Oct.)
  Tle t{};
  ASSERT_TRUE(parse_tle(kL1, kL2, t).ok());
  EXPECT_EQ(t.epoch_jd_day, 2455110.5);
  EXPECT_EQ(t.epoch_jd_fraction, 0.82913737);  // exact: 82913737 / 1e8, one rounding
}

TEST(TleEpoch, YearPivotAndCalendar) {
  EXPECT_EQ(tle_full_year(57), 1957);
  EXPECT_EQ(tle_full_year(99), 1999);
  EXPECT_EQ(tle_full_year(0), 2000);
  EXPECT_EQ(tle_full_year(56), 2056);
  // erfa.cal2jd: 1957-01-01 2435839.5, 1999-01-01 2451179.5, 2000-01-01 2451544.5,
  // 2056-01-01 2471998.5, 2008-12-31 2454831.5 (leap day 366), 2056-12-31 2472363.5.
  EXPECT_EQ(parse_epoch("57001.00000000").epoch_jd_day, 2435839.5);
  EXPECT_EQ(parse_epoch("99001.00000000").epoch_jd_day, 2451179.5);
  EXPECT_EQ(parse_epoch("00001.00000000").epoch_jd_day, 2451544.5);
  EXPECT_EQ(parse_epoch("56001.00000000").epoch_jd_day, 2471998.5);
  EXPECT_EQ(parse_epoch("08366.50000000").epoch_jd_day, 2454831.5);
  EXPECT_EQ(parse_epoch("56366.99999999").epoch_jd_day, 2472363.5);
  EXPECT_EQ(parse_epoch("57001.00000000").epoch_year, 1957);
  EXPECT_EQ(parse_epoch("56001.00000000").epoch_year, 2056);
  EXPECT_EQ(parse_epoch("08366.50000000").epoch_jd_fraction, 0.5);
}

TEST(TleEpoch, VerificationSetEpochs) {
  // python3-sgp4 twoline2rv: 00005 -> 2451722.5 + 0.78495062, 88888 -> 2444513.5 + 0.98708465.
  const Tle a = parse_epoch("00179.78495062");
  EXPECT_EQ(a.epoch_jd_day, 2451722.5);
  EXPECT_EQ(a.epoch_jd_fraction, 0.78495062);
  const Tle b = parse_epoch("80275.98708465");
  EXPECT_EQ(b.epoch_jd_day, 2444513.5);
  EXPECT_EQ(b.epoch_jd_fraction, 0.98708465);
}

TEST(TleEpoch, Age) {
  Tle t{};
  ASSERT_TRUE(parse_tle(kL1, kL2, t).ok());
  // Half a day after the epoch: 2455111.5 + 0.32913737.
  EXPECT_NEAR(tle_age_days(t, 2455111.5, 0.32913737), 0.5, 1e-14);
  EXPECT_NEAR(tle_minutes_since_epoch(t, 2455111.5, 0.32913737), 720.0, 1e-11);
  // Thirty days later, with the date in a different split (2455141.0 + 0.32913737 = epoch + 30 d).
  EXPECT_NEAR(tle_age_days(t, 2455141.0, 0.32913737), 30.0, 1e-12);
  // Before the epoch the age is negative; at the epoch it is exactly zero.
  EXPECT_NEAR(tle_age_days(t, 2455110.5, 0.0), -0.82913737, 1e-14);
  EXPECT_EQ(tle_age_days(t, t.epoch_jd_day, t.epoch_jd_fraction), 0.0);
  // 1 us resolution survives the split form (a single JD double resolves only ~40 us).
  const double one_us_day = 1e-6 / 86400.0;
  EXPECT_NEAR(tle_age_days(t, t.epoch_jd_day, t.epoch_jd_fraction + one_us_day) * 86400.0e6,
              1.0, 1e-6);
}

}  // namespace
}  // namespace adcs::est
