// Calendar <-> split JD, UTC -> TT and GMST against published examples and ERFA.
#include <gtest/gtest.h>

#include <cmath>

#include "estimation/time/calendar.hpp"
#include "estimation/time/gmst.hpp"
#include "estimation/time/time_scales.hpp"
#include "tests/unit/time/time_oracle_data.hpp"

namespace adcs::est {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Calendar, J2000Epoch) {
  const auto jd = jd_from_calendar(CalendarDate{2000, 1, 1, 12, 0, 0.0});
  ASSERT_TRUE(jd.ok());
  EXPECT_EQ(jd.value().day, 2451544.5);
  EXPECT_EQ(jd.value().frac, 0.5);
  EXPECT_EQ(jd.value().jd(), kJdJ2000);
}

TEST(Calendar, ValladoExample3_4) {
  // Vallado 4th ed. Example 3-4: 1996 Oct 26, 14:20:00 UT -> JD 2450383.09722222.
  const auto jd = jd_from_calendar(CalendarDate{1996, 10, 26, 14, 20, 0.0});
  ASSERT_TRUE(jd.ok());
  EXPECT_NEAR(jd.value().jd(), 2450383.09722222, 5e-9);
}

TEST(Calendar, MjdZeroAndGregorianLeapYears) {
  // MJD 0 = 1858-11-17T00:00 (JD 2400000.5); 2000 is a leap year, 1900 and 2100 are not.
  EXPECT_EQ(jd_from_calendar(CalendarDate{1858, 11, 17, 0, 0, 0.0}).value().day, 2400000.5);
  EXPECT_EQ(days_in_month(2000, 2), 29);
  EXPECT_EQ(days_in_month(1900, 2), 28);
  EXPECT_EQ(days_in_month(2100, 2), 28);
  EXPECT_EQ(days_in_month(2024, 2), 29);
  EXPECT_EQ(jd_from_calendar(CalendarDate{2023, 2, 29, 0, 0, 0.0}).status(), Status::OutOfRange);
  EXPECT_EQ(jd_from_calendar(CalendarDate{2023, 13, 1, 0, 0, 0.0}).status(), Status::OutOfRange);
  EXPECT_EQ(jd_from_calendar(CalendarDate{2023, 1, 1, 12, 30, 60.0}).status(), Status::OutOfRange);
}

TEST(Calendar, RoundTripKeepsMicroseconds) {
  // Split JD keeps sub-microsecond resolution; a single double near 2.46e6 d would not.
  for (int k = 0; k < 200; ++k) {
    const CalendarDate c{1980 + k / 5, 1 + k % 12, 1 + (k * 7) % 28, (k * 5) % 24, (k * 13) % 60,
                         static_cast<double>((k * 17) % 60) + 0.123456};
    const auto jd = jd_from_calendar(c);
    ASSERT_TRUE(jd.ok());
    const CalendarDate b = calendar_from_jd(jd.value());
    EXPECT_EQ(b.year, c.year);
    EXPECT_EQ(b.month, c.month);
    EXPECT_EQ(b.day, c.day);
    EXPECT_EQ(b.hour, c.hour);
    EXPECT_EQ(b.minute, c.minute);
    EXPECT_NEAR(b.second, c.second, 1e-6);
  }
}

TEST(TimeScales, TtMatchesErfaAndTaiMinusUtc) {
  // oracle: erfa.dtf2d -> utctai -> taitt and erfa.dat (scripts/oracle_sun.py).
  int checked = 0, out_of_range = 0;
  for (const auto& r : oracle::kTimeRows) {
    const CalendarDate c{r.y, r.mo, r.d, r.h, r.mi, r.s};
    const auto tt = jd_tt_from_utc(c);
    const auto dat = tai_minus_utc_s(c);
    if (r.y > 2027 || (r.y == 2027 && r.mo > 6)) {  // past the table's validity
      EXPECT_EQ(tt.status(), Status::OutOfRange);
      EXPECT_EQ(dat.status(), Status::OutOfRange);
      ++out_of_range;
      continue;
    }
    ASSERT_TRUE(tt.ok());
    ASSERT_TRUE(dat.ok());
    EXPECT_EQ(static_cast<double>(dat.value()), r.tai_utc_s) << r.y << "-" << r.mo << "-" << r.d;
    const double diff_s = ((tt.value().day - r.jd_tt1) + (tt.value().frac - r.jd_tt2)) * 86400.0;
    EXPECT_NEAR(diff_s, 0.0, 2e-6) << r.y << "-" << r.mo << "-" << r.d;
    ++checked;
  }
  EXPECT_GE(checked, 40);
  EXPECT_GE(out_of_range, 5);
}

TEST(Gmst, ValladoExample3_5) {
  // Vallado 4th ed. Example 3-5: 1992 Aug 20, 12:14 UT1 (JD 2448855.009722) ->
  // GMST = 152.578787810 deg.
  const auto jd = jd_from_calendar(CalendarDate{1992, 8, 20, 12, 14, 0.0});
  ASSERT_TRUE(jd.ok());
  // The book prints 9 decimals from a rounded JD; erfa.gmst82 gives 152.5787878517 like us.
  EXPECT_NEAR(gmst82_rad(jd.value()) * 180.0 / kPi, 152.578787810, 1e-7);
}

TEST(Gmst, RangeAndSiderealRate) {
  const JulianDate a{2460000.5, 0.25};
  const JulianDate b{2460000.5, 0.25 + 1.0 / 86400.0};
  const double ga = gmst82_rad(a), gb = gmst82_rad(b);
  EXPECT_GE(ga, 0.0);
  EXPECT_LT(ga, 2.0 * kPi);
  EXPECT_NEAR(gb - ga, 7.2921158553e-5, 1e-12);  // Earth rotation rate [rad/s], Vallado Eq. 3-40
}

}  // namespace
}  // namespace adcs::est
